"""Bottom-fixed turbine runs (paper Section 4.1.2, Table 2, Figs. 10-11): a validated
case to results on disk, and the summary of several cases."""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import xarray as xr

from fowtsim.cases.control_study import control_schedule
from fowtsim.cases.platform_runs import write_netcdf
from fowtsim.cases.schema import FixedTurbineCase
from fowtsim.control.schedule import ControlError
from fowtsim.control.strategies import PaperController, strategy
from fowtsim.io.errors import InputFileError
from fowtsim.io.tables import write_csv
from fowtsim.io.turbines import load_turbine, umaine_semi_dir
from fowtsim.io.turbsim import read_bts
from fowtsim.post.statistics import channel_statistics
from fowtsim.sim.fixed import FixedTurbine
from fowtsim.wind.field import WindField, steady_field
from fowtsim.wind.turbulence import TurbulenceSpec, generate_turbulence

SUMMARY_CHANNELS = ("RotSpeed", "BldPitch1", "GenTq", "GenPwr", "RotThrust", "Wind1VelX", "RAwind")


@dataclass
class FixedRun:
    case: FixedTurbineCase
    dataset: xr.Dataset
    statistics: dict
    files: list[Path]


def build_wind(case: FixedTurbineCase, hub_height: float, source: Path | None) -> WindField:
    w = case.wind
    if w.kind == "steady":
        return steady_field(w.mean, hub_height, w.shear, duration=1.0, dt=1.0)
    if w.kind == "turbulent":
        return generate_turbulence(TurbulenceSpec(
            mean_speed=w.mean, duration=case.duration + case.dt, dt=case.dt, seed=w.seed,
            turbulence_class=w.turbulence_class, turbulence_intensity=w.ti, hub_height=hub_height,
            shear_exponent=w.shear))
    path = Path(w.file)
    if not path.is_absolute() and source is not None:
        path = Path(source).parent / path
    grid = read_bts(path)
    return WindField(y=grid.y, z=grid.z, dt=grid.dt, u=grid.u, propagation_speed=grid.hub_speed,
                     periodic=grid.periodic)


def strategy_parameters(case: FixedTurbineCase):
    """The paper-family strategy of a case with its overrides (None for rosco/python).

    Rates and gains of the case file are in deg/s and deg/(m/s)."""
    c = case.control
    if c.strategy in ("rosco", "python"):
        return None
    overrides = dict(c.parameters)
    for key in ("max_pitch_rate", "constant_k_beta"):
        if key in overrides:
            overrides[key] = np.deg2rad(float(overrides[key]))
    return strategy(c.strategy, **overrides)


def build_controller(case: FixedTurbineCase, turbine, schedule, source: Path | None):
    c = case.control
    if c.strategy == "rosco":
        from fowtsim.control.rosco_bridge import RoscoController

        discon = Path(c.discon) if c.discon else umaine_semi_dir() / "IEA-15-240-RWT-UMaineSemi_DISCON.IN"
        if c.discon and not discon.is_absolute() and source is not None:
            discon = Path(source).parent / discon
        return RoscoController(discon, case.dt, turbine.drivetrain.gearbox_ratio,
                               turbine.drivetrain.generator_efficiency)
    if c.strategy == "python":
        module, _, name = c.python.partition(":")
        try:
            cls = getattr(importlib.import_module(module), name)
        except (ImportError, AttributeError) as exc:
            raise ControlError(f"control.python: cannot import {c.python!r} ({exc})") from None
        controller = cls(**c.parameters)
        for method in ("reset", "step"):
            if not callable(getattr(controller, method, None)):
                raise ControlError(f"control.python: {c.python} has no {method}() method")
        return controller
    return PaperController(turbine, schedule, strategy_parameters(case), case.dt)


def run_fixed_case(case: FixedTurbineCase, out_dir: str | Path | None = None,
                   source: Path | None = None, progress=None) -> FixedRun:
    """Run a bottom-fixed case from the steady operating point of its mean wind speed and
    write ``NAME.nc``, ``NAME_statistics.csv`` and ``NAME.png``."""
    turbine = load_turbine(case.turbine)
    params = strategy_parameters(case)
    tuning = {} if params is None else dict(pitch_tuning=(params.pitch_omega, params.pitch_zeta),
                                            torque_tuning=(params.torque_omega, params.torque_zeta))
    cs, schedule, disk = control_schedule(turbine, case.rotor.n_radial, case.rotor.n_azimuth, **tuning)
    wind = build_wind(case, turbine.rotor.hub_height, source)
    try:
        controller = build_controller(case, turbine, cs, source)
        sim = FixedTurbine(turbine, disk, wind, controller, case.dt, case.control.wind_signal)
    except ValueError as exc:
        raise InputFileError(source, str(exc)) from None
    mean = case.wind.mean if case.wind.mean is not None else float(wind.propagation_speed)
    op = schedule.operating_point(min(max(mean, turbine.limits.cut_in_wind_speed), turbine.limits.cut_out_wind_speed))
    try:
        ds = sim.run(case.duration, op.rotor_speed, op.pitch, op.generator_torque)
    finally:
        if hasattr(controller, "close"):
            controller.close()
    ds.attrs.update(case=case.name, case_json=case.model_dump_json(), mean_wind_speed=mean)
    stats = channel_statistics(ds, case.output.statistics_after)
    files: list[Path] = []
    if out_dir is not None:
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        files.append(write_netcdf(ds, out / f"{case.name}.nc"))
        files.append(write_csv(stats, out / f"{case.name}_statistics.csv"))
        if case.output.plots:
            from fowtsim.plots.fixed import plot_fixed_series

            files.append(plot_fixed_series(ds, out / f"{case.name}.png", case.name))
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
