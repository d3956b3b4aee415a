"""Floating-turbine runs (paper Section 4.2): a validated case to results on disk, and
the summary of several cases (the statistics of Figs. 19-22, 24, 25 and Tables 5-6).

Every output file is written atomically; a run that goes unstable writes its time
series up to the failure as ``<name>_failed.nc`` and never replaces an earlier result.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from fowtsim.cases.platform_runs import _external_series, build_platform, build_waves, finish_run, save_partial
from fowtsim.cases.schema import FloatingTurbineCase
from fowtsim.cases.turbine_setup import (build_controller, build_wind, initial_operating_point, strategy_meta,
                                        turbine_schedule)
from fowtsim.errors import ModelError
from fowtsim.io.errors import InputFileError
from fowtsim.io.tables import write_csv
from fowtsim.io.turbines import load_turbine
from fowtsim.post.spectra import power_spectrum
from fowtsim.sim.floating import FloatingTurbine
from fowtsim.sim.platform import PlatformModel, SimulationUnstable

SUMMARY_CHANNELS = ("PtfmSurge", "PtfmHeave", "PtfmPitch", "RotSpeed", "BldPitch1", "GenTq", "GenPwr",
                    "RtFldFxh", "RelWindX", "TwrBsMyt", "YawBrFxp", "RotThrust")


@dataclass
class FloatingRun:
    case: FloatingTurbineCase
    dataset: xr.Dataset
    statistics: dict
    files: list[Path]


def build_floating(case: FloatingTurbineCase, source: Path | None = None,
                   threads: int = 1) -> tuple[FloatingTurbine, object]:
    """The coupled model of a case (its rotor solved on ``threads``) and the operating
    point it starts from."""
    turbine = load_turbine(case.turbine)
    platform, mass = build_platform(case, source)
    dt = case.time_step
    waves = build_waves(case, platform.water_depth, dt)
    cs, schedule, disk = turbine_schedule(turbine, case.control, case.rotor, threads, source)
    wind = build_wind(case.wind, case.duration, dt, turbine.rotor.hub_height, source, threads)
    try:
        model = PlatformModel.build(platform, waves, dt=dt, duration=case.duration, drag_model=case.hydro.drag,
                                    mooring_model=case.mooring.model, radiation_memory=case.hydro.radiation_memory,
                                    strip_length=case.hydro.strip_length, mass=mass, wave_ramp=case.waves.ramp,
                                    free_dofs=tuple(case.dofs))
        controller = build_controller(case.control, dt, turbine, cs, source)
        sim = FloatingTurbine(turbine, model, disk, wind, controller, case.control.wind_signal,
                              thrust_ramp=case.thrust_ramp, moordyn_dt=case.mooring.moordyn_dt)
    except ModelError as exc:
        raise InputFileError(source, str(exc)) from None
    mean = case.wind.mean if case.wind.mean is not None else float(wind.propagation_speed)
    return sim, initial_operating_point(schedule, turbine, mean)


def run_start(case: FloatingTurbineCase, sim: FloatingTurbine, op) -> tuple[np.ndarray, np.ndarray | None, dict]:
    """Where a case's run starts (the equilibrium plus the case's initial offset), its
    external load series and its metadata."""
    ini = case.initial
    offset = np.array([ini.surge, ini.sway, ini.heave, *np.deg2rad([ini.roll, ini.pitch, ini.yaw])])
    q_eq = sim.initial_pose(op.rotor_speed, op.pitch, op.generator_torque)
    meta = {"case": case.name, "case_json": case.model_dump_json(), "mass_preset": case.mass,
            **strategy_meta(case.control),
            "mean_wind_speed": float(case.wind.mean if case.wind.mean is not None else sim.wind.propagation_speed),
            "rated_rotor_speed_rpm": sim.turbine.limits.rated_rotor_speed * 30 / np.pi}
    return q_eq + offset, _external_series(case, sim.platform.n_steps, sim.platform.dt), meta


def run_floating_case(case: FloatingTurbineCase, out_dir: str | Path | None = None,
                      source: Path | None = None, progress=None, threads: int = 1) -> FloatingRun:
    """Simulate a floating-turbine case; write ``<name>.nc``, ``<name>_statistics.csv``
    and ``<name>.png`` (platform pitch, rotor speed, blade pitch, thrust: Figs. 13, 15)."""
    started = time.perf_counter()  # the run's own wall time, set-up included (run_time_s)
    sim, op = build_floating(case, source, threads)
    model = sim.platform
    q0, external, meta = run_start(case, sim, op)
    out = Path(out_dir) if out_dir is not None else None
    try:
        ds = sim.run(op.rotor_speed, op.pitch, op.generator_torque, q0=q0, external_force=external, meta=meta,
                     progress=progress)
    except SimulationUnstable as exc:
        save_partial(exc, out, case.name)
        raise
    finally:
        if hasattr(sim.controller, "close"):
            sim.controller.close()

    def plot(path):
        from fowtsim.plots.floating import plot_floating_series

        return plot_floating_series(ds, path, f"{case.name}: {model.waves.description}")
    ds.attrs["run_time_s"] = round(time.perf_counter() - started, 3)
    stats, files = finish_run(ds, case, out, plot)
    return FloatingRun(case, ds, stats, files)


def summary_rows(runs: list[FloatingRun]) -> dict[str, list]:
    """Mean, std and max of the summary channels per case, with the overspeed ratio
    (max rotor speed over rated, minus one: Fig. 25)."""
    rows: dict[str, list] = {"case": [], "mean_wind_speed": [], "strategy": [], "waves": [], "wind": []}
    for ch in SUMMARY_CHANNELS:
        for stat in ("mean", "std", "max"):
            rows[f"{ch}_{stat}"] = []
    rows["overspeed_ratio"] = []
    for run in runs:
        ds = run.dataset
        rows["case"].append(run.case.name)
        rows["mean_wind_speed"].append(float(ds.attrs["mean_wind_speed"]))
        rows["strategy"].append(run.case.control.strategy)
        rows["waves"].append(run.case.waves.kind)
        rows["wind"].append(run.case.wind.kind)
        window = ds.sel(time=slice(run.case.output.statistics_after, None))
        for ch in SUMMARY_CHANNELS:
            # structural channels need the turbine's structure (an OpenFAST deck): NaN without
            x = window[ch].values if ch in window else np.array([np.nan])
            rows[f"{ch}_mean"].append(float(np.mean(x)))
            rows[f"{ch}_std"].append(float(np.std(x)))
            rows[f"{ch}_max"].append(float(np.max(x)))
        rows["overspeed_ratio"].append(float(np.max(window.RotSpeed.values)) / float(ds.attrs["rated_rotor_speed_rpm"])
                                       - 1.0)
    return rows


def summarise_floating_runs(runs: list[FloatingRun], out_dir: str | Path, plots: bool = True) -> list[Path]:
    """``floating_summary.csv`` and, for several cases, the statistics against the mean
    wind speed, one line per control strategy (Figs. 19, 21, 22, 24, 25), the platform-pitch
    spectra (Figs. 17, 23, 26) and thrust against hub velocity (Fig. 18), each over the
    statistics window."""
    rows = summary_rows(runs)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    files = [write_csv(rows, out / "floating_summary.csv")]
    if plots and len(runs) > 1:
        from fowtsim.plots.floating import plot_floating_summary, plot_pitch_spectra, plot_thrust_loops

        files.append(plot_floating_summary(rows, out / "floating_statistics.png"))
        windows = [r.dataset.sel(time=slice(r.case.output.statistics_after, None)) for r in runs]
        curves = []
        for run, w in zip(runs, windows):
            dt = float(run.dataset.attrs["dt"])
            # 600 s segments resolve the pitch (0.036 Hz) and wave peaks; a shorter window is one segment
            f, psd = power_spectrum(w.PtfmPitch.values, dt, segment=min(600.0, w.time.size * dt))
            curves.append((run.case.name, f, psd))
        files.append(plot_pitch_spectra(curves, out / "floating_pitch_psd.png"))
        files.append(plot_thrust_loops(windows, [r.case.name for r in runs], out / "floating_thrust_loops.png"))
    return files
