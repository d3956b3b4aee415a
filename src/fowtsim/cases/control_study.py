"""Controller set-up for a turbine: the steady schedule, the gains and Fig. 12."""

from __future__ import annotations

import dataclasses
import hashlib
import logging
import pickle
import zipfile
from collections import OrderedDict
from importlib import metadata
from pathlib import Path

import numpy as np

from fowtsim._numerics.jit import cache_enabled, cache_root, fowtsim_source_hash
from fowtsim.aero.operating_points import OperatingPoint, OperatingSchedule
from fowtsim.aero.rotor import BemtState, RotorDisk
from fowtsim.aero.steady import SteadyRotor
from fowtsim.control.schedule import CONSTANT_K_BETA, DEFAULT_NEAR_RATED_FIT, ControlSchedule
from fowtsim.io.tables import atomic_path, write_csv
from fowtsim.model.turbine import Turbine

log = logging.getLogger(__name__)


# The steady operating points of a turbine's disk, kept for the process (the cases of a
# sweep, a stability map or a reproduction share their turbine): content key -> (points,
# rated wind speed, the steady solver's state after them). 1796 warm BEMT solves, 0.77 s
# an IEA 15 MW schedule at 50 x 36 sectors, otherwise made again for every case. They are
# also kept on disk for other processes (:func:`_stored_points_path`).
_STEADY_POINTS: OrderedDict[str, tuple] = OrderedDict()
_STEADY_POINTS_KEPT = 8


def _steady_points_key(turbine: Turbine, n_radial: int, n_azimuth: int, blade_geometry: str,
                       wind_speeds: np.ndarray | None) -> str | None:
    """A digest of everything the steady points depend on (the turbine's whole content, the
    disk, the table's speeds), or None when the turbine cannot be serialised."""
    speeds = None if wind_speeds is None else np.asarray(wind_speeds, float)
    try:
        blob = pickle.dumps((turbine, int(n_radial), int(n_azimuth), str(blade_geometry), speeds), protocol=5)
    except (pickle.PicklingError, TypeError, AttributeError):
        return None
    return hashlib.sha256(blob).hexdigest()


def _keep_points(key: str, points: tuple, rated: float, state: BemtState, n_solves: int) -> None:
    _STEADY_POINTS[key] = (points, rated, state, n_solves)
    while len(_STEADY_POINTS) > _STEADY_POINTS_KEPT:
        _STEADY_POINTS.popitem(last=False)


def _stored_points_path(key: str | None) -> Path | None:
    """Where the steady points of content key ``key`` are kept across processes:
    ``$FOWTSIM_CACHE_DIR/schedule/<hash>.npz``, the hash of the key, fowtsim's source
    hash (its BEMT and schedule code, the numba version) and the numpy and scipy versions
    (the root finders), so no other code's points are ever read. None when the key is
    None or ``FOWTSIM_SCHEDULE_CACHE=off``."""
    if key is None or not cache_enabled("FOWTSIM_SCHEDULE_CACHE"):
        return None
    what = f"{key}|{fowtsim_source_hash()}|numpy {np.__version__}|scipy {metadata.version('scipy')}"
    return cache_root() / "schedule" / f"{hashlib.sha256(what.encode()).hexdigest()[:32]}.npz"


_STATE_ARRAYS = ("phi", "slope", "sectors", "work")


def _load_points(path: Path) -> tuple | None:
    """(points, rated wind speed, steady solver state, solves) from ``path``, or None when
    it is not there or not whole (then they are made again)."""
    try:
        with np.load(path, allow_pickle=False) as stored:
            columns = {f.name: stored[f.name] for f in dataclasses.fields(OperatingPoint)}
            state = BemtState(**{name: stored[name] for name in _STATE_ARRAYS}, warm=bool(stored["warm"]),
                              n_evals=int(stored["n_evals"]))
            rated, n_solves = float(stored["rated"]), int(stored["n_solves"])
    except (OSError, ValueError, KeyError, EOFError, zipfile.BadZipFile):
        return None
    n = columns["wind_speed"].size
    if any(column.shape != (n,) for column in columns.values()):
        return None
    points = tuple(OperatingPoint(**{name: str(column[i]) if name == "region" else float(column[i])
                                     for name, column in columns.items()}) for i in range(n))
    return points, rated, state, n_solves


def _store_points(path: Path, points: tuple, rated: float, state: BemtState, n_solves: int) -> None:
    columns = {f.name: np.array([getattr(p, f.name) for p in points]) for f in dataclasses.fields(OperatingPoint)}
    arrays = {name: getattr(state, name) for name in _STATE_ARRAYS}
    try:
        with atomic_path(path) as tmp, open(tmp, "wb") as fh:
            np.savez(fh, **columns, **arrays, warm=state.warm, n_evals=state.n_evals, rated=rated, n_solves=n_solves)
    except OSError as exc:  # a read-only or full disk costs the next process the solves, nothing more
        log.warning("could not keep the steady operating points in %s: %s", path.parent, exc)


def control_schedule(turbine: Turbine, n_radial: int = 50, n_azimuth: int = 36,
                     pitch_tuning=(0.04, 1.0), torque_tuning=(0.08, 1.0),
                     wind_speeds: np.ndarray | None = None,
                     blade_geometry: str = "straight",
                     near_rated_fit: tuple[float, float] = DEFAULT_NEAR_RATED_FIT,
                     ) -> tuple[ControlSchedule, OperatingSchedule, RotorDisk]:
    """The controller schedule of ``turbine`` from its steady BEMT operating points
    (``blade_geometry``: ``straight`` or ``curved``, :class:`RotorDisk`; ``near_rated_fit``:
    the pitch gains' fit band [m/s above rated], :meth:`ControlSchedule.from_points`).

    The default table is every 0.5 m/s from cut-in to cut-out, and every 0.05 m/s over the
    2 m/s above rated, where the gains change fastest (k_beta's transition, Eq. 29).

    The operating points are made once for a turbine of the same content and the same
    disk: a later call, in this process or (through ``$FOWTSIM_CACHE_DIR/schedule``, off
    with ``FOWTSIM_SCHEDULE_CACHE=off``) in another one run by the same fowtsim, numba,
    numpy and scipy, gets them with the steady solver's state as the first left it (its
    warm start), so every number that follows is the same bit for bit."""
    disk = RotorDisk.from_rotor(turbine.rotor, n_radial, n_azimuth, geometry=blade_geometry)
    steady = SteadyRotor(disk)
    key = _steady_points_key(turbine, n_radial, n_azimuth, blade_geometry, wind_speeds)
    found = _STEADY_POINTS.get(key) if key is not None else None
    stored = _stored_points_path(key)
    if found is None and stored is not None:
        found = _load_points(stored)
        if found is not None:
            _keep_points(key, *found)
    if found is not None:
        _STEADY_POINTS.move_to_end(key)
        points, rated, state, n_solves = found
        points = list(points)
        steady.state, steady.n_solves = state.copy(), n_solves
        schedule = OperatingSchedule(turbine, steady, rated)
    else:
        schedule = OperatingSchedule(turbine, steady)
        lim = turbine.limits
        if wind_speeds is None:
            coarse = np.arange(lim.cut_in_wind_speed, lim.cut_out_wind_speed + 1e-9, 0.5)
            near_rated = schedule.rated_wind_speed + np.arange(0.05, 2.0 + 1e-9, 0.05)
            wind_speeds = np.unique(np.concatenate([coarse, near_rated[near_rated < lim.cut_out_wind_speed]]))
        points = schedule.table(wind_speeds)
        if key is not None:
            _keep_points(key, tuple(points), schedule.rated_wind_speed, steady.state.copy(), steady.n_solves)
            if stored is not None:
                _store_points(stored, *_STEADY_POINTS[key])
    cs = ControlSchedule.from_points(turbine, points, schedule.rated_wind_speed, pitch_tuning=pitch_tuning,
                                     torque_tuning=torque_tuning, near_rated_fit=tuple(near_rated_fit))
    return cs, schedule, disk


def gain_study(turbine: Turbine, out_dir: str | Path, plots: bool = True, **kwargs) -> list[Path]:
    """Write ``control_gains.csv`` and ``fig12_gains.png``."""
    cs, _, _ = control_schedule(turbine, **kwargs)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    files = [write_csv(cs.columns(), out / "control_gains.csv")]
    if plots:
        from fowtsim.plots.control import plot_gains

        files.append(plot_gains(cs.columns(), cs.rated_wind_speed, np.rad2deg(CONSTANT_K_BETA),
                                out / "fig12_gains.png"))
    return files
