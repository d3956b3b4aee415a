"""Platform-only runs: a validated case to results on disk, and the free-decay study.

Every output file is written atomically; a failed run writes its partial time series
under a ``*_failed.nc`` name and never replaces results of an earlier good run.
"""

from __future__ import annotations

import time
import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from fowtsim.cases.schema import PlatformCase
from fowtsim.errors import ModelError
from fowtsim.io.errors import InputFileError, write_error
from fowtsim.io.results import write_results
from fowtsim.io.platforms import DEFAULT_PLATFORM, load_platform, paper_table1_mass
from fowtsim.io.tables import write_csv
from fowtsim.model.platform import DOF_NAMES, Platform
from fowtsim.post.statistics import channel_statistics
from fowtsim.sim.drivers import free_decay, simulate_platform, static_equilibrium
from fowtsim.sim.platform import PlatformModel, SimulationUnstable
from fowtsim.sim.state import DOF_CHANNEL
from fowtsim.waves.realisation import WaveRealisation

log = logging.getLogger(__name__)

# free-decay defaults per DOF: initial offset (m or deg) and duration (s)
DECAY_DEFAULTS = {"surge": (10.0, 1500.0), "sway": (10.0, 1500.0), "heave": (3.0, 300.0),
                  "roll": (4.0, 400.0), "pitch": (4.0, 400.0), "yaw": (4.0, 900.0)}


def write_run_files(ds: xr.Dataset, stats: dict, out: Path, name: str, plot=None) -> list[Path]:
    """``<name>.nc``, ``<name>_statistics.csv`` and, when ``plot(path)`` is given,
    ``<name>.png`` in ``out``, each written atomically. If one cannot be written (a full
    disk, a refused permission) the ones written before it are removed too, so a run that
    failed to keep its results leaves none that look finished; the error names the file."""
    out.mkdir(parents=True, exist_ok=True)
    writers = [(out / f"{name}.nc", lambda p: write_results(ds, p)),
               (out / f"{name}_statistics.csv", lambda p: write_csv(stats, p))]
    if plot is not None:
        writers.append((out / f"{name}.png", plot))
    files: list[Path] = []
    for path, write in writers:
        try:
            files.append(Path(write(path)))
        except (OSError, RuntimeError, InputFileError) as exc:
            for done in files:
                done.unlink(missing_ok=True)
            raise (exc if isinstance(exc, InputFileError) else write_error(path, exc)) from None
    return files


def finish_run(ds: xr.Dataset, case, out: Path | None, plot) -> tuple[dict, list[Path]]:
    """Statistics over the case's window and, with ``out``, the run's files; ``plot(path)``
    draws the figure when the case asks for plots."""
    stats = channel_statistics(ds, case.output.statistics_after)
    if out is None:
        return stats, []
    return stats, write_run_files(ds, stats, Path(out), case.name, plot if case.output.plots else None)


def save_partial(exc: SimulationUnstable, out: Path | None, name: str) -> None:
    """The time series of an unstable run up to the failure, as ``<name>_failed.nc``."""
    if out is not None and exc.partial is not None:
        Path(out).mkdir(parents=True, exist_ok=True)
        # marked, so no later reading takes it for a finished run
        exc.partial.attrs["status"] = f"failed: {exc}"
        exc.partial.attrs["failure_time_s"] = float(exc.time)
        write_results(exc.partial, Path(out) / f"{name}_failed.nc")


def build_platform(case: PlatformCase, source: Path | None = None) -> tuple[Platform, object]:
    """The platform of a case, with its mass preset and water depth; checks the depth."""
    platform = load_platform(case.platform, case.members_from)
    if case.water_depth is not None:
        if case.water_depth <= platform.draft:
            raise InputFileError(source, f"water_depth {case.water_depth} m is not below the platform "
                                         f"draft {platform.draft} m", "water_depth")
        lines = platform.mooring.lines if platform.mooring is not None and case.mooring.model != "none" else ()
        off = [(i + 1, -line.anchor[2]) for i, line in enumerate(lines)
               if abs(-line.anchor[2] - case.water_depth) > 0.01 * case.water_depth]
        if off:
            k, depth = off[0]
            where = platform.mooring.source or "the platform's lines"
            raise InputFileError(source, f"water_depth {case.water_depth:g} m does not match the mooring: line {k}'s "
                                         f"anchor is on a seabed {depth:g} m deep ({where}); give lines anchored at "
                                         "this depth, or mooring.model: none", "water_depth")
        platform = platform.replace(water_depth=case.water_depth)
    if case.hydro.database == "capytaine":
        from fowtsim.hydro.capytaine_bridge import solve_platform
        from fowtsim.io.capytaine import hydro_database_from_capytaine

        h = case.hydro
        omega = np.arange(h.omega_step, h.omega_max + 0.5 * h.omega_step, h.omega_step)
        ds = solve_platform(platform.members, omega, headings_deg=(case.waves.heading,),
                            water_depth=platform.water_depth, water_density=platform.hydro.water_density,
                            gravity=platform.hydro.gravity, panel_size=h.panel_size)
        platform = platform.replace(hydro=hydro_database_from_capytaine(ds))
    mass = paper_table1_mass(platform) if case.mass == "paper-table1" else platform.mass
    return platform, mass


def build_waves(case: PlatformCase, depth: float, dt: float) -> WaveRealisation:
    w = case.waves
    if w.kind == "regular":
        return WaveRealisation.regular(w.height, w.period, heading_deg=w.heading, depth=depth,
                                       phase_deg=w.phase)
    if w.kind == "jonswap":
        return WaveRealisation.irregular_jonswap(w.hs, w.tp, gamma=w.gamma, duration=case.duration + dt,
                                                 dt=dt, seed=w.seed, heading_deg=w.heading, depth=depth)
    return WaveRealisation.still_water(depth)


def _external_series(case: PlatformCase, n_steps: int, dt: float) -> np.ndarray | None:
    e = case.external_load
    load = np.array([e.fx, e.fy, e.fz, e.mx, e.my, e.mz])
    if not np.any(load):
        return None
    t = np.arange(n_steps + 1) * dt
    ramp = np.clip(t / e.ramp, 0.0, 1.0) if e.ramp > 0 else np.ones_like(t)
    return ramp[:, None] * load[None, :]


@dataclass
class PlatformRun:
    dataset: xr.Dataset
    statistics: dict
    files: list[Path]


def run_platform_case(case: PlatformCase, out_dir: str | Path | None = None,
                      source: Path | None = None, progress=None) -> PlatformRun:
    """Simulate a platform case; write ``<name>.nc``, ``<name>_statistics.csv`` and plots."""
    started = time.perf_counter()  # the run's own wall time, set-up included (run_time_s)
    platform, mass = build_platform(case, source)
    dt = case.time_step
    waves = build_waves(case, platform.water_depth, dt)
    try:
        model = PlatformModel.build(platform, waves, dt=dt, duration=case.duration,
                                    drag_model=case.hydro.drag, mooring_model=case.mooring.model,
                                    radiation_memory=case.hydro.radiation_memory,
                                    strip_length=case.hydro.strip_length, mass=mass,
                                    wave_ramp=case.waves.ramp, free_dofs=tuple(case.dofs))
    except ModelError as exc:
        raise InputFileError(source, str(exc)) from None
    external = _external_series(case, model.n_steps, dt)
    q_eq = static_equilibrium(model)
    ini = case.initial
    q0 = q_eq + np.array([ini.surge, ini.sway, ini.heave, *np.deg2rad([ini.roll, ini.pitch, ini.yaw])])
    meta = {"case": case.name, "case_json": case.model_dump_json(), "mass_preset": case.mass}
    out = Path(out_dir) if out_dir is not None else None
    try:
        ds = simulate_platform(model, q0, external_force=external, moordyn_dt=case.mooring.moordyn_dt,
                               meta=meta, progress=progress)
    except SimulationUnstable as exc:
        save_partial(exc, out, case.name)
        raise

    def plot(path):
        from fowtsim.plots.platform import plot_platform_series

        return plot_platform_series(ds, path, f"{case.name}: {waves.description}")
    ds.attrs["run_time_s"] = round(time.perf_counter() - started, 3)
    stats, files = finish_run(ds, case, out, plot)
    return PlatformRun(ds, stats, files)


def decay_study(dofs: list[str] | None = None, out_dir: str | Path | None = None, *,
                platform: str = DEFAULT_PLATFORM, mass_preset: str = "deck", drag_model: str = "members",
                mooring_model: str = "quasi-static", dt: float = 0.05, plots: bool = True) -> dict:
    """Free decays of the given DOFs; writes ``natural_frequencies.csv`` (dof, frequency_hz,
    period_s, damping_ratio) and ``decay.png``."""
    dofs = list(dofs or ["surge", "heave", "pitch", "yaw"])
    for d in dofs:
        if d not in DOF_NAMES:
            raise InputFileError(None, f"unknown dof {d!r}: give one of {', '.join(DOF_NAMES)}", "--dof")
    plat = load_platform(platform)
    mass = paper_table1_mass(plat) if mass_preset == "paper-table1" else plat.mass
    rows = {k: [] for k in ("dof", "frequency_hz", "period_s", "damping_ratio")}
    records = []
    for d in dofs:
        amplitude, duration = DECAY_DEFAULTS[d]
        ds, r = free_decay(plat, d, amplitude, duration=duration, dt=dt, drag_model=drag_model,
                           mooring_model=mooring_model, mass=mass)
        log.info("%s: T = %.2f s, zeta = %.4f", d, r["period_s"], r["damping_ratio"])
        for k in rows:
            rows[k].append(r[k])
        records.append((DOF_CHANNEL[d], ds, r))
    files = []
    if out_dir is not None:
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        files.append(write_csv(rows, out / "natural_frequencies.csv"))
        if plots:
            from fowtsim.plots.platform import plot_decays

            files.append(plot_decays(records, out / "decay.png"))
    return {"table": rows, "files": files, "records": records}
