"""A disk cache of generated turbulence fields, keyed by everything that decides the field.

The cases of a sweep often share a field (the three strategies of a DLC 1.6 wind speed and
seed, HHwind and RAwind control of one wind): generating it once saves most of a case's
set-up (an hour of the paper's 21 x 21 grid takes seconds to tens of seconds; loading it
back takes a fraction of a second). The key is a hash of the turbulence specification
(mean speed, class or TI, shear, grid, duration, dt, seed, the band tolerance and the
scaling), the dtype, :data:`GENERATOR_VERSION` and the numpy and scipy versions (the random
stream and the Cholesky factors), so a field is never reused for other settings or after
the generator changes.

Files live in ``$FOWTSIM_CACHE_DIR/wind`` (else ``~/.cache/fowtsim/wind``): per key a
``.npy`` of the velocities and a ``.json`` of the rest, each written to a temporary file and
renamed, the ``.json`` last, so a reader never sees half a field and workers that generate
the same field at once each write a whole, identical one. Fields not read for the longest
time are deleted when the folder grows past ``$FOWTSIM_WIND_CACHE_GB`` (default 20 GB);
``FOWTSIM_WIND_CACHE=off`` turns the cache off.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import logging
import os
from importlib import metadata
from pathlib import Path
from typing import Callable

import numpy as np

from fowtsim._numerics.jit import cache_enabled, cache_root
from fowtsim.io.tables import atomic_path
from fowtsim.wind.field import WindField
from fowtsim.wind.turbulence import GENERATOR_VERSION, TurbulenceSpec, generate_turbulence

log = logging.getLogger(__name__)


def cache_dir() -> Path:
    return cache_root() / "wind"


def enabled() -> bool:
    return cache_enabled("FOWTSIM_WIND_CACHE")


def field_key(spec: TurbulenceSpec, dtype=np.float32) -> str:
    """The hash (24 hex digits) of what decides the generated field."""
    what = {"spec": dataclasses.asdict(spec), "dtype": np.dtype(dtype).str, "generator": GENERATOR_VERSION,
            "numpy": np.__version__, "scipy": metadata.version("scipy")}
    return hashlib.sha256(json.dumps(what, sort_keys=True).encode()).hexdigest()[:24]


def _load(folder: Path, key: str) -> WindField | None:
    meta_path, data_path = folder / f"{key}.json", folder / f"{key}.npy"
    try:
        meta = json.loads(meta_path.read_text())
        u = np.load(data_path, allow_pickle=False)
    except (OSError, ValueError):
        return None  # not there, or not whole: generate it again
    if list(u.shape) != meta["shape"] or u.dtype.str != meta["dtype"]:
        return None
    try:
        os.utime(meta_path)  # read now: the last to be evicted
    except OSError:
        pass  # a read-only cache still serves its fields
    return WindField(y=np.asarray(meta["y"], float), z=np.asarray(meta["z"], float), dt=float(meta["dt"]), u=u,
                     propagation_speed=float(meta["propagation_speed"]), periodic=bool(meta["periodic"]))


def _store(folder: Path, key: str, field: WindField, spec: TurbulenceSpec) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    with atomic_path(folder / f"{key}.npy") as tmp, open(tmp, "wb") as fh:
        np.save(fh, np.ascontiguousarray(field.u), allow_pickle=False)
    meta = {"y": field.y.tolist(), "z": field.z.tolist(), "dt": field.dt, "propagation_speed": field.propagation_speed,
            "periodic": field.periodic, "shape": list(field.u.shape), "dtype": field.u.dtype.str,
            "spec": dataclasses.asdict(spec), "generator": GENERATOR_VERSION}
    with atomic_path(folder / f"{key}.json") as tmp:
        tmp.write_text(json.dumps(meta))


def _evict(folder: Path, keep: str) -> None:
    limit = float(os.environ.get("FOWTSIM_WIND_CACHE_GB", "20")) * 1e9
    entries = []
    for meta in folder.glob("*.json"):
        data = meta.with_suffix(".npy")
        try:
            entries.append((meta.stat().st_mtime, meta, data, data.stat().st_size))
        except OSError:
            continue
    total = sum(e[3] for e in entries)
    for _, meta, data, size in sorted(entries):
        if total <= limit:
            break
        if meta.stem == keep:
            continue
        for path in (meta, data):
            path.unlink(missing_ok=True)
        total -= size


def cached_turbulence(spec: TurbulenceSpec, progress: Callable[[int, int], None] | None = None,
                      dtype=np.float32, threads: int = 1) -> WindField:
    """:func:`~fowtsim.wind.turbulence.generate_turbulence` through the cache: the field
    of ``spec`` from disk if it was generated before, else generated (on ``threads``
    threads: the same field, so not part of the key) and stored."""
    if not enabled():
        return generate_turbulence(spec, progress, dtype, threads)
    folder = cache_dir()
    key = field_key(spec, dtype)
    found = _load(folder, key)
    if found is not None:
        log.info("wind field %s from the cache", key)
        return found
    field = generate_turbulence(spec, progress, dtype, threads)
    try:
        _store(folder, key, field, spec)
        _evict(folder, key)
    except OSError as exc:  # a full or read-only disk costs the next run the generation, nothing more
        log.warning("could not store the wind field in %s: %s", folder, exc)
    return field
