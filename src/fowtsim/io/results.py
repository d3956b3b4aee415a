"""Results files: a run's NetCDF with its provenance, and a sweep folder opened as one
labelled ``xarray.Dataset`` over its varied keys (as Capytaine returns its parameter
sweeps).

Provenance attributes of every results file: ``fowtsim_version``, ``created_utc`` and the
versions of the packages that shape the numbers (numpy, numba, xarray, and rosco, moordyn,
capytaine where installed).
"""

from __future__ import annotations

import csv
import datetime as _dt
import os
import re
import uuid
from importlib import metadata
from pathlib import Path

import numpy as np
import xarray as xr

from fowtsim.io.errors import InputFileError, write_error
from fowtsim.io.tables import atomic_path

_STATISTIC = re.compile(r"_(mean|std|max)$")  # the summary's statistics columns
_PACKAGES = ("fowtsim", "numpy", "numba", "xarray", "rosco", "moordyn", "capytaine")


def provenance() -> dict[str, str]:
    """Versions of fowtsim and the packages its numbers depend on, and the time (UTC)."""
    out = {}
    for name in _PACKAGES:
        try:
            out[f"{name}_version"] = metadata.version(name)
        except metadata.PackageNotFoundError:
            continue
    out["created_utc"] = _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")
    return out


def write_results(ds: xr.Dataset, path: str | Path) -> Path:
    """Write ``ds`` as NetCDF atomically (a failed write leaves no file that looks
    finished), with the provenance attributes added."""
    ds = ds.copy()
    ds.attrs.update(provenance())
    try:
        with atomic_path(path) as tmp:
            ds.to_netcdf(tmp, engine="netcdf4")
    except (OSError, RuntimeError) as exc:  # no space, no permission: named, no partial file left
        raise write_error(path, exc, needed_bytes=ds.nbytes) from None
    return Path(path)


def check_writable(folder: str | Path) -> Path:
    """Make ``folder`` and check a file can be written in it, before anything runs (a
    read-only or missing disk found after an hour of simulation loses the hour). The check
    file's name is this call's own: a sweep's workers check one folder at the same moment,
    and with one shared name a worker's unlink found the file already gone and its case
    failed as "not writable"."""
    out = Path(folder)
    try:
        out.mkdir(parents=True, exist_ok=True)
        check = out / f".fowtsim-write-check.{os.getpid()}.{uuid.uuid4().hex}"
        with atomic_path(check) as tmp:
            Path(tmp).write_bytes(b"ok")
        check.unlink()
    except OSError as exc:
        raise InputFileError(out, f"output folder is not writable: {exc.strerror or exc}") from None
    return out


def _number(text: str):
    if text == "":
        return float("nan")  # a key this case does not vary
    try:
        return float(text)
    except ValueError:
        return text


def open_sweep(folder: str | Path, series: bool = True) -> xr.Dataset:
    """A sweep folder (``fowtsim sweep --out``) as one Dataset over its cases.

    Dimension ``case`` (the case names); a coordinate per varied key of the sweep (the
    columns of ``sweep_summary.csv`` that are not statistics, e.g. ``wind.mean``,
    ``control.strategy``; NaN where a case does not vary the key) and ``status``; the statistics of every channel
    (``PtfmPitch_std``, ...) as variables over ``case``; and, with ``series`` and when the
    finished cases share one time axis, every channel's time series over (case, time)
    (NaN for cases that did not finish).
    """
    folder = Path(folder)
    summary = folder / "sweep_summary.csv"
    if not summary.is_file():
        raise InputFileError(folder, "no sweep_summary.csv: not a sweep folder (run `fowtsim sweep --out` into it)")
    with open(summary, newline="") as fh:
        rows = list(csv.DictReader(fh))
    if not rows or "status" not in rows[0]:
        raise InputFileError(summary, "has no cases or no status column")
    columns = list(rows[0])
    stats = [c for c in columns if _STATISTIC.search(c)]
    varied = [c for c in columns if c not in ("case", "status") and c not in stats]
    names = [r["case"] for r in rows]
    coords = {"case": names, "status": ("case", [r["status"] for r in rows])}
    for key in varied:
        values = [_number(r[key]) for r in rows]
        if not all(isinstance(v, float) for v in values):
            values = [str(v) for v in values]
        coords[key] = ("case", values)
    data = {k: ("case", np.array([float(r[k]) if r.get(k, "") != "" else np.nan for r in rows])) for k in stats}
    ds = xr.Dataset(data, coords=coords)
    ds.attrs.update(source=str(folder))
    if series:
        runs = {n: folder / f"{n}.nc" for n, r in zip(names, rows) if r["status"] == "ok" and (folder / f"{n}.nc").is_file()}
        opened = {n: xr.open_dataset(p) for n, p in runs.items()}
        try:
            times = [d.time.values for d in opened.values()]
            if opened and all(t.shape == times[0].shape and np.array_equal(t, times[0]) for t in times):
                channels = [v for v in next(iter(opened.values())).data_vars]
                for ch in channels:
                    block = np.full((len(names), times[0].size), np.nan)
                    for i, n in enumerate(names):
                        if n in opened and ch in opened[n]:
                            block[i] = opened[n][ch].values
                    attrs = next(iter(opened.values()))[ch].attrs
                    ds[ch] = (("case", "time"), block, dict(attrs))
                ds = ds.assign_coords(time=("time", times[0], {"units": "s"}))
            elif opened:
                ds.attrs["series"] = "not included: the cases have different time axes (open each NAME.nc)"
        finally:
            for d in opened.values():
                d.close()
    return ds
