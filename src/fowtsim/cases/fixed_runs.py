"""Bottom-fixed turbine runs (paper Section 4.1.2, Table 2, Figs. 10-11): a validated
case to results on disk, and the summary of several cases."""

from __future__ import annotations

import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from fowtsim.cases.platform_runs import finish_run, save_partial
from fowtsim.cases.schema import FixedTurbineCase
from fowtsim.cases.turbine_setup import (build_controller, build_wind, initial_operating_point, strategy_meta,
                                        turbine_schedule)
from fowtsim.errors import ModelError
from fowtsim.io.errors import InputFileError
from fowtsim.io.tables import write_csv
from fowtsim.io.turbines import load_turbine
from fowtsim.sim.fixed import FixedTurbine
from fowtsim.sim.platform import SimulationUnstable

SUMMARY_CHANNELS = ("RotSpeed", "BldPitch1", "GenTq", "GenPwr", "RtFldFxh", "Wind1VelX", "RAwind")


@dataclass
class FixedRun:
    case: FixedTurbineCase
    dataset: xr.Dataset
    statistics: dict
    files: list[Path]


def run_fixed_case(case: FixedTurbineCase, out_dir: str | Path | None = None,
                   source: Path | None = None, progress=None, threads: int = 1) -> FixedRun:
    """Run a bottom-fixed case from the steady operating point of its mean wind speed and
    write ``NAME.nc``, ``NAME_statistics.csv`` and ``NAME.png``."""
    started = time.perf_counter()  # the run's own wall time, set-up included (run_time_s)
    turbine = load_turbine(case.turbine)
    cs, schedule, disk = turbine_schedule(turbine, case.control, case.rotor, threads, source)
    wind = build_wind(case.wind, case.duration, case.dt, turbine.rotor.hub_height, source, threads)
    try:
        controller = build_controller(case.control, case.dt, turbine, cs, source)
        sim = FixedTurbine(turbine, disk, wind, controller, case.dt, case.control.wind_signal)
    except ModelError as exc:
        raise InputFileError(source, str(exc)) from None
    mean = case.wind.mean if case.wind.mean is not None else float(wind.propagation_speed)
    op = initial_operating_point(schedule, turbine, mean)
    try:
        ds = sim.run(case.duration, op.rotor_speed, op.pitch, op.generator_torque)
    except SimulationUnstable as exc:
        exc.partial.attrs.update(case=case.name, case_json=case.model_dump_json(), mean_wind_speed=mean,
                                 **strategy_meta(case.control))
        save_partial(exc, Path(out_dir) if out_dir is not None else None, case.name)
        raise
    finally:
        if hasattr(controller, "close"):
            controller.close()
    ds.attrs.update(case=case.name, case_json=case.model_dump_json(), mean_wind_speed=mean, **strategy_meta(case.control))

    def plot(path):
        from fowtsim.plots.fixed import plot_fixed_series

        return plot_fixed_series(ds, path, case.name)
    ds.attrs["run_time_s"] = round(time.perf_counter() - started, 3)
    stats, files = finish_run(ds, case, out_dir, plot)
    return FixedRun(case, ds, stats, files)


def summarise_fixed_runs(runs: list[FixedRun], out_dir: str | Path, plots: bool = True) -> list[Path]:
    """``summary.csv`` (mean, std, max per channel and case) and, for several cases, the
    Fig. 11-style comparison of HHwind and RAwind control."""
    rows: dict[str, list] = {"case": [], "mean_wind_speed": [], "wind_signal": [], "strategy": []}
    for ch in SUMMARY_CHANNELS:
        for stat in ("mean", "std", "max"):
            rows[f"{ch}_{stat}"] = []
    for run in runs:
        rows["case"].append(run.case.name)
        rows["mean_wind_speed"].append(float(run.dataset.attrs["mean_wind_speed"]))
        rows["wind_signal"].append(run.case.control.wind_signal)
        rows["strategy"].append(run.case.control.strategy)
        window = run.dataset.sel(time=slice(run.case.output.statistics_after, None))
        for ch in SUMMARY_CHANNELS:
            x = window[ch].values
            rows[f"{ch}_mean"].append(float(np.mean(x)))
            rows[f"{ch}_std"].append(float(np.std(x)))
            rows[f"{ch}_max"].append(float(np.max(x)))
    out = Path(out_dir)
    files = [write_csv(rows, out / "summary.csv")]
    if plots and len(runs) > 1:
        from fowtsim.plots.fixed import plot_fixed_summary

        files.append(plot_fixed_summary(rows, out / "fig11_statistics.png"))
    return files
