"""Sweeps of cases (design-load-case tables, parameter studies) run serially or on Dask.

A sweep file::

    kind: sweep
    name: dlc16
    base: dlc16_12mps_modified.yaml        # a case file (relative to this file) or a mapping
    rows:                                  # linked values: one set per row (Table 4)
      - {wind.mean: 8, waves.hs: 8.0, waves.tp: 12.7}
      - {wind.mean: 10, waves.hs: 8.1, waves.tp: 12.8}
    matrix:                                # every combination, with every row
      control.strategy: [baseline, const_kbeta, modified]

Keys are dotted paths into the case (``wind.mean``, ``control.parameters.pitch_omega``).
Every expanded case is validated before anything runs. Each case writes its own files
atomically (``<name>.nc``, ``<name>_statistics.csv``, or ``<name>_failed.json`` with the
reason); a case whose files exist is skipped, so an interrupted sweep resumes where it
stopped and loses nothing. ``sweep_summary.csv`` (one row per case: the varied values and
mean/std/max of every channel) is rewritten after every finished case.
"""

from __future__ import annotations

import copy
import csv
import datetime as _dt
import itertools
import json
import logging
import os
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterator

import yaml
from pydantic import Field, ValidationError

from fowtsim.cases.schema import _format_error, _Strict, parse_case
from fowtsim.io.errors import InputFileError, NoSpaceError, write_error
from fowtsim.io.tables import atomic_path, write_csv


class Sweep(_Strict):
    kind: str = Field("sweep", pattern="^sweep$", description="file kind")
    name: str = Field(description="sweep name, the prefix of every case name")
    base: str | dict[str, Any] = Field(description="the case every run starts from: a case file or a mapping")
    rows: list[dict[str, Any]] = Field(default_factory=list, description="linked overrides, one case set per row")
    matrix: dict[str, list[Any]] = Field(default_factory=dict,
                                         description="overrides whose every combination runs with every row")


@dataclass
class SweepCase:
    name: str
    values: dict[str, Any]
    case: Any  # a validated case model
    source: Path | None = None  # the file its relative paths are relative to


@dataclass
class SweepResult:
    cases: list[SweepCase]
    ran: list[str] = field(default_factory=list)
    skipped: list[str] = field(default_factory=list)  # finished before: not run again
    failed: dict[str, str] = field(default_factory=dict)  # failed in this run
    failed_before: dict[str, str] = field(default_factory=dict)  # failed in an earlier run, not retried
    summary: Path | None = None
    summary_error: str | None = None  # why the summary could not be written (a full disk)
    stopped: str | None = None  # why the sweep stopped before its last case (a full disk)
    not_run: list[str] = field(default_factory=list)  # cases it did not reach


def load_sweep(path: str | Path) -> tuple[Sweep, list[SweepCase]]:
    """Read a sweep file and expand and validate its cases."""
    p = Path(path)
    if not p.is_file():
        raise InputFileError(p, "sweep file not found")
    try:
        data = yaml.safe_load(p.read_text()) or {}
    except yaml.YAMLError as exc:
        raise InputFileError(p, f"not valid YAML: {exc}") from None
    try:
        sweep = Sweep.model_validate(data)
    except ValidationError as exc:
        raise InputFileError(p, _format_error(exc)) from None
    return sweep, expand_sweep(sweep, p)


def _set(mapping: dict, dotted: str, value: Any, source) -> None:
    keys = dotted.split(".")
    node = mapping
    for k in keys[:-1]:
        nxt = node.setdefault(k, {})
        if not isinstance(nxt, dict):
            raise InputFileError(source, f"{dotted}: {k} is not a mapping in the base case")
        node = nxt
    node[keys[-1]] = value


def _label(key: str, value: Any) -> str:
    leaf = key.split(".")[-1]
    if isinstance(value, str):
        return value
    if isinstance(value, bool):
        return f"{leaf}-{'on' if value else 'off'}"
    if isinstance(value, (int, float)):
        return f"{leaf}{value:g}"
    if isinstance(value, dict):
        return "-".join(_label(k, v) for k, v in value.items())
    if isinstance(value, (list, tuple)):
        return f"{leaf}-" + "-".join(str(v) for v in value)
    return f"{leaf}-{value}"


def expand_sweep(sweep: Sweep, source: Path | None = None) -> list[SweepCase]:
    """The cases of a sweep: every row combined with every point of the matrix."""
    if isinstance(sweep.base, str):
        base_path = Path(sweep.base)
        if not base_path.is_absolute() and source is not None:
            base_path = Path(source).parent / base_path
        if not base_path.is_file():
            raise InputFileError(source, f"base: case file {base_path} not found", "base")
        base = yaml.safe_load(base_path.read_text()) or {}
        base_source = base_path
    else:
        base, base_source = dict(sweep.base), source
    keys = list(sweep.matrix)
    combos = list(itertools.product(*(sweep.matrix[k] for k in keys))) or [()]
    rows = sweep.rows or [{}]
    cases, names = [], set()
    for row in rows:
        for combo in combos:
            values = {**row, **dict(zip(keys, combo))}
            data = copy.deepcopy(base)
            for k, v in values.items():
                _set(data, k, v, source)
            name = "_".join([sweep.name] + [_label(k, v) for k, v in values.items()])
            if name in names:
                name = f"{name}_{len(cases):03d}"
            names.add(name)
            data["name"] = name
            try:
                case = parse_case(data, base_source)
            except InputFileError as exc:
                raise InputFileError(source, f"case {name} ({values}): {exc}") from None
            cases.append(SweepCase(name, values, case, base_source))
    return cases


def _text(path: Path | None) -> str | None:
    return str(Path(path).resolve()) if path is not None else None


def case_state(out: Path, name: str) -> str:
    """``done``, ``failed`` (it has a ``_failed.json``) or ``to run``."""
    if (out / f"{name}.nc").is_file() and (out / f"{name}_statistics.csv").is_file():
        return "done"
    return "failed" if (out / f"{name}_failed.json").is_file() else "to run"


def _failure_message(out: Path, name: str) -> str:
    try:
        return json.loads((out / f"{name}_failed.json").read_text()).get("message", "")
    except (OSError, ValueError):
        return "(its _failed.json cannot be read)"


@contextmanager
def folder_lock(out: Path) -> Iterator[None]:
    """Hold ``out``'s sweep lock (``.fowtsim-sweep.lock``) while a sweep runs into it: a
    second sweep into the same folder is refused, naming the holder, instead of running
    the same cases beside the first and mixing their results. The operating system drops
    the lock with the process, so a killed sweep leaves no stale lock."""
    import fcntl
    import socket

    out.mkdir(parents=True, exist_ok=True)
    path = out / ".fowtsim-sweep.lock"
    fh = open(path, "a+")
    try:
        try:
            fcntl.flock(fh, fcntl.LOCK_EX | fcntl.LOCK_NB)
        except BlockingIOError:
            fh.seek(0)
            holder = fh.read().strip() or "another process"
            raise InputFileError(out, f"another sweep is running into this folder ({holder}): wait for it to "
                                      "finish, or give this one another --out") from None
        fh.seek(0)
        fh.truncate()
        started = _dt.datetime.now(_dt.timezone.utc).isoformat(timespec="seconds")
        fh.write(f"pid {os.getpid()} on {socket.gethostname()}, since {started}\n")
        fh.flush()
        yield
    finally:
        fh.close()


def _done(out: Path, name: str, retry_failed: bool = False) -> bool:
    """Finished, or failed and not to be retried; a case that failed only because the disk
    was full is not the case's fault and runs again."""
    finished = (out / f"{name}.nc").is_file() and (out / f"{name}_statistics.csv").is_file()
    failed = out / f"{name}_failed.json"
    return finished or (not retry_failed and failed.is_file() and not _failed_for_space(failed))


def _failed_for_space(failed: Path) -> bool:
    try:
        return bool(json.loads(failed.read_text()).get("no_space", False))
    except (OSError, ValueError):
        return False


def _stored_case(out: Path, name: str) -> tuple[str | None, str | None]:
    """The case (as JSON) whose results the folder holds under ``name``, if it says, and
    the resolved strategy parameters it ran with (``strategy_json``; None if not recorded)."""
    nc = out / f"{name}.nc"
    if nc.is_file():
        import xarray as xr

        with xr.open_dataset(nc) as ds:
            return ds.attrs.get("case_json"), ds.attrs.get("strategy_json")
    failed = out / f"{name}_failed.json"
    if failed.is_file():
        record = json.loads(failed.read_text())
        return record.get("case_json"), record.get("strategy_json")
    return None, None


def _first_difference(a: Any, b: Any, path: str = "") -> tuple[str, Any, Any] | None:
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b)):
            found = _first_difference(a.get(key), b.get(key), f"{path}.{key}" if path else key)
            if found:
                return found
        return None
    return None if a == b else (path, a, b)


def _as_run_then(case: Any) -> Any:
    """A stored case with the keys added since whose default is not what the old run did,
    set to what it did: turbulence stored without ``wind.period`` was made with the exact
    period (the turbulence generator's version 1; the default is now the smooth one)."""
    wind = case.get("wind") if isinstance(case, dict) else None
    if isinstance(wind, dict) and wind.get("kind") == "turbulent" and "period" not in wind:
        return {**case, "wind": {**wind, "period": "exact"}}
    return case


def _stored_difference(out: Path, c: SweepCase) -> tuple[str, Any, Any] | None:
    """The first setting in which the case stored under ``c.name`` differs from ``c``
    (None: the same case, or nothing stored). The stored case is read through today's
    schema first, so a key added since with its default (which reproduces what the old
    run did without it) is no difference, and one whose default does not is set to what
    the old run did (:func:`_as_run_then`); a stored case today's schema refuses is
    compared as it was written."""
    stored, strategy_then = _stored_case(out, c.name)
    if stored is None:
        return None
    have = _as_run_then(json.loads(stored))
    try:
        have = json.loads(parse_case(have).model_dump_json())
    except (InputFileError, ValidationError, ValueError, TypeError):
        pass  # a key removed or renamed since: compared as written, so it differs
    found = _first_difference(json.loads(c.case.model_dump_json()), have)
    return found or _strategy_difference(c, strategy_then)


def _strategy_difference(c: SweepCase, strategy_then: str | None) -> tuple[str, Any, Any] | None:
    """The first resolved strategy parameter in which the stored run differs from what the
    case resolves to today (a strategy's default changed since); a run that did not record
    them is compared with what the strategies were until they were recorded."""
    from fowtsim.cases.schema import strategy_overrides
    from fowtsim.cases.turbine_setup import strategy_meta
    from fowtsim.control.strategies import unrecorded_parameters

    control = getattr(c.case, "control", None)
    now = strategy_meta(control).get("strategy_json") if control is not None else None
    if now is None:
        return None
    if strategy_then is not None:
        then = json.loads(strategy_then)
    else:
        then = json.loads(json.dumps(unrecorded_parameters(control.strategy,
                                                           **strategy_overrides(control.strategy, control.parameters))))
    found = _first_difference(json.loads(now), then)
    return None if found is None else (f"control.parameters.{found[0]} (the strategy's default)", *found[1:])


def check_same_case(out: Path, c: SweepCase) -> None:
    """Refuse to resume over results of a different case stored under the same name (a
    sweep file edited since, or another sweep in the same folder): they would be taken
    for this case's."""
    found = _stored_difference(out, c)
    if found:
        key, want, have = found
        raise InputFileError(out, f"holds results of a different case under the name {c.name}: {key} is "
                                  f"{have!r} there and {want!r} in this sweep; give the sweep another --out "
                                  f"folder, or delete {c.name}.* there to run it again", key)


RESULT_SUFFIXES = (".nc", "_statistics.csv", "_failed.json", "_failed.nc", ".png")


def discard_if_changed(out: Path, c: SweepCase) -> tuple[str, Any, Any] | None:
    """Delete the results stored under ``c.name`` if they are of a different case (for a
    folder whose runs one program owns and defines, as ``fowtsim reproduce`` does: a case
    it now defines otherwise runs again instead of being refused). Returns the first setting
    that differs, (key, value now, value stored), if they were deleted, else None."""
    found = _stored_difference(out, c)
    if found is None:
        return None
    for suffix in RESULT_SUFFIXES:
        (out / f"{c.name}{suffix}").unlink(missing_ok=True)
    return found


def run_case_file(case_json: str, out_dir: str, source: str | None) -> dict:
    """Run one validated case (as JSON) into ``out_dir``; a worker's task. Returns
    {"case", "status", "message"}; a failure is written to ``<name>_failed.json``."""
    from fowtsim.cases.runner import simulate

    case = parse_case(json.loads(case_json), source)
    out = Path(out_dir)
    failed = out / f"{case.name}_failed.json"
    try:
        simulate(case, out, source=source)
        failed.unlink(missing_ok=True)  # a retried case that now runs is no longer failed
        return {"case": case.name, "status": "ok", "message": ""}
    except Exception as exc:  # noqa: BLE001 - a sweep records every failure and goes on
        record = {"case": case.name, "status": "failed", "message": f"{type(exc).__name__}: {exc}",
                  "case_json": case.model_dump_json(), "no_space": isinstance(exc, NoSpaceError),
                  **_strategy_record_of(case)}
        try:
            with atomic_path(failed) as tmp:
                Path(tmp).write_text(json.dumps(record, indent=1))
        except OSError as write_exc:  # the disk that refused the results may refuse this too
            record["message"] += f" (and its {failed.name} could not be written: {write_exc.strerror or write_exc})"
        return record


def _strategy_record_of(case: Any) -> dict:
    from fowtsim.cases.turbine_setup import strategy_meta

    control = getattr(case, "control", None)
    try:
        return strategy_meta(control) if control is not None else {}
    except ValueError:  # the case's own parameters refused: nothing resolved to record
        return {}


def write_summary(cases: list[SweepCase], out: Path) -> Path:
    """``sweep_summary.csv`` from the per-case files that exist (the varied values, the
    status, mean/std/max of every channel, and the DEL and time of the maximum of every
    structural load channel), and ``sweep_settings.csv`` (every setting of every case)."""
    rows: list[dict[str, Any]] = []
    for c in cases:
        row: dict[str, Any] = {"case": c.name, **{k: v for k, v in c.values.items()}}
        failed = out / f"{c.name}_failed.json"
        stats = out / f"{c.name}_statistics.csv"
        if failed.is_file():
            row["status"] = "failed: " + json.loads(failed.read_text()).get("message", "")
        elif stats.is_file():
            row["status"] = "ok"
            with open(stats) as fh:
                for r in csv.DictReader(fh):
                    for stat in ("mean", "std", "max"):
                        row[f"{r['channel']}_{stat}"] = float(r[stat])
                    # structural loads: their DEL and when their extreme occurred
                    if r.get("del") not in (None, "", "nan"):
                        row[f"{r['channel']}_del"] = float(r["del"])
                        row[f"{r['channel']}_time_of_max"] = float(r["time_of_max"])
        else:
            row["status"] = "not run"
        rows.append(row)
    write_settings(cases, out)
    return write_csv(_table(rows), out / "sweep_summary.csv")


def _table(rows: list[dict[str, Any]]) -> dict[str, list]:
    columns: list[str] = []
    for r in rows:
        columns += [k for k in r if k not in columns]
    return {k: [r.get(k, "") for r in rows] for k in columns}


def _flatten(value: Any, prefix: str = "") -> dict[str, Any]:
    if isinstance(value, dict):
        out: dict[str, Any] = {}
        for key, item in value.items():
            out.update(_flatten(item, f"{prefix}.{key}" if prefix else str(key)))
        return out
    return {prefix: json.dumps(value) if isinstance(value, list) else ("" if value is None else value)}


def write_settings(cases: list[SweepCase], out: Path) -> Path:
    """``sweep_settings.csv``: every setting of every case, varied and fixed alike, as the
    fully expanded case (SI units, defaults filled in) with dotted keys, one row per case,
    so a summary row can be traced to exactly what ran (each result file also carries its
    case as ``case_json``)."""
    rows = [{"case": c.name, **_flatten(json.loads(c.case.model_dump_json()))} for c in cases]
    return write_csv(_table(rows), out / "sweep_settings.csv")


def _worker_environ() -> dict[str, object]:
    """The environment a local worker process starts with (read by glibc's malloc at start):
    Dask's own (one BLAS thread, ``MALLOC_TRIM_THRESHOLD_``), except that by default the
    worker keeps the memory it frees (``MALLOC_MMAP_MAX_=0``: large arrays come from the
    heap, and a trim threshold above any case's size). A case's large arrays (the wind
    field, the wave kinematics, the results) are freed and made again by the next case; on
    a virtual machine whose freed pages go back to the host, touching them again costs
    about 12 ms per MB (1.7-1.9 s for 384 MB freed 4 s before, against 0.06 s kept), which
    a worker pays case after case otherwise. ``FOWTSIM_WORKER_MEMORY=return`` gives Dask's
    default (memory back to the system as soon as it is freed)."""
    import importlib

    import dask

    importlib.import_module("distributed")  # registers the defaults of Dask's workers

    environ = dict(dask.config.get("distributed.nanny.pre-spawn-environ", {}) or {})
    if os.environ.get("FOWTSIM_WORKER_MEMORY", "keep").strip().lower() != "return":
        environ.update({"MALLOC_MMAP_MAX_": 0, "MALLOC_TRIM_THRESHOLD_": 1 << 40})
    return environ


def run_sweep(cases: list[SweepCase], out_dir: str | Path, *, workers: int = 2, serial: bool = False,
              scheduler: str | None = None, retry_failed: bool = False,
              progress: Callable[[int, int], None] | None = None) -> SweepResult:
    """Run the cases not yet done: serially, on a local Dask cluster of ``workers``
    single-threaded processes, or on the Dask scheduler at ``scheduler`` (its workers must
    see ``out_dir``). Failed cases are skipped too unless ``retry_failed``."""
    out = Path(out_dir)
    with folder_lock(out):
        return _run_sweep(cases, out, workers=workers, serial=serial, scheduler=scheduler, retry_failed=retry_failed,
                          progress=progress)


def _run_sweep(cases, out: Path, *, workers, serial, scheduler, retry_failed, progress) -> SweepResult:
    result = SweepResult(cases)
    todo = []
    for c in cases:
        if _done(out, c.name, retry_failed):
            check_same_case(out, c)
            if case_state(out, c.name) == "failed":
                result.failed_before[c.name] = _failure_message(out, c.name)
            else:
                result.skipped.append(c.name)
        else:
            todo.append(c)
    total, finished = len(todo), 0

    def record(rec: dict) -> None:
        nonlocal finished
        finished += 1
        if rec["status"] == "ok":
            result.ran.append(rec["case"])
        else:
            result.failed[rec["case"]] = rec["message"]
            if rec.get("no_space") and result.stopped is None:
                # every later case would run to its end and fail the same way
                result.stopped = f"no space left for the results in {out} ({rec['case']})"
        _summary(cases, out, result)
        if progress is not None:
            progress(finished, total)

    if todo and (serial or (workers <= 1 and scheduler is None)):
        for c in todo:
            if result.stopped is not None:
                break
            record(run_case_file(c.case.model_dump_json(by_alias=True), str(out), _text(c.source)))
    elif todo:
        from dask.distributed import Client, LocalCluster, as_completed

        # one thread per worker, BLAS included (inherited by the worker processes): two
        # workers each running two OpenBLAS threads on two cores made a turbulence field's
        # Cholesky factors five times slower; the factors are the same either way. numba's
        # pool size goes to the workers only: changed in this process after numba started
        # its pool, numba refuses to compile anything more
        for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
            os.environ.setdefault(var, "1")
        if not logging.getLogger().isEnabledFor(logging.INFO):
            logging.getLogger("distributed").setLevel(logging.WARNING)
        if scheduler is not None:
            cluster, client = None, Client(scheduler)
        else:
            import dask

            with dask.config.set({"distributed.nanny.pre-spawn-environ": _worker_environ()}):
                cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                                       dashboard_address=None, env={"NUMBA_NUM_THREADS": "1"})
            client = Client(cluster)
        try:
            futures = client.map(run_case_file, [c.case.model_dump_json(by_alias=True) for c in todo],
                                 [str(out.resolve())] * total, [_text(c.source) for c in todo], pure=False)
            for fut in as_completed(futures):
                record(fut.result())
                if result.stopped is not None:
                    client.cancel(futures)  # the cases still queued or running
                    break
        finally:
            client.close()
            if cluster is not None:
                cluster.close()
    _summary(cases, out, result)
    done = set(result.ran) | set(result.failed) | set(result.skipped) | set(result.failed_before)
    result.not_run = [c.name for c in cases if c.name not in done]
    return result


def _summary(cases: list[SweepCase], out: Path, result: SweepResult) -> None:
    """Write the summary; on a full disk keep going without it and say so."""
    try:
        result.summary = write_summary(cases, out)
        result.summary_error = None
    except OSError as exc:
        result.summary_error = str(write_error(out / "sweep_summary.csv", exc))
