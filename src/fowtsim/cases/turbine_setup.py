"""What the turbine cases share: the wind field, the strategy and the controller of a
case, and the controller's steady schedule."""

from __future__ import annotations

import importlib
import json
from pathlib import Path

from fowtsim.cases.control_study import control_schedule
from fowtsim.aero.dynamic_inflow import DynamicInflow
from fowtsim.aero.unsteady_airfoil import UnsteadyAirfoil
from fowtsim.cases.schema import Control, Rotor as RotorOptions, Wind, strategy_overrides
from fowtsim.control.schedule import ControlError
from fowtsim.control.strategies import PaperController, parameters_record, strategy
from fowtsim.io.errors import InputFileError, require_file
from fowtsim.io.openfast import check_discon
from fowtsim.io.turbines import umaine_semi_dir
from fowtsim.io.turbsim import read_bts
from fowtsim.wind.field import WindField, steady_field
from fowtsim.cases.wind_cache import cached_turbulence
from fowtsim.wind.turbulence import TurbulenceSpec


def build_wind(w: Wind, duration: float, dt: float, hub_height: float, source: Path | None,
               threads: int = 1) -> WindField:
    """The wind field of a case: steady, IEC turbulent over ``duration`` at ``dt`` (made on
    ``threads`` threads, the same field), or a TurbSim file (relative to the case file)."""
    if w.kind == "steady":
        return steady_field(w.mean, hub_height, w.shear, duration=1.0, dt=1.0)
    if w.kind == "turbulent":
        return cached_turbulence(TurbulenceSpec(
            mean_speed=w.mean, duration=duration + dt, dt=dt, seed=w.seed,
            turbulence_class=w.turbulence_class, turbulence_intensity=w.ti, hub_height=hub_height,
            shear_exponent=w.shear, period=w.period), threads=threads)
    path = Path(w.file)
    if not path.is_absolute() and source is not None:
        path = Path(source).parent / path
    grid = read_bts(path)
    return WindField(y=grid.y, z=grid.z, dt=grid.dt, u=grid.u, propagation_speed=grid.hub_speed,
                     periodic=grid.periodic)


def strategy_parameters(c: Control):
    """The paper-family strategy of a case's control block with its overrides in SI (None
    for rosco/python)."""
    if c.strategy in ("rosco", "python"):
        return None
    return strategy(c.strategy, **strategy_overrides(c.strategy, c.parameters))


def strategy_meta(c: Control) -> dict:
    """``{"strategy_json": ...}``, the resolved parameters of a case's paper-family strategy
    as its results record them (a default changed since the run shows against them;
    :func:`fowtsim.cases.sweep.check_same_case`), or {} for rosco/python."""
    params = strategy_parameters(c)
    return {} if params is None else {"strategy_json": json.dumps(parameters_record(params), sort_keys=True)}


def turbine_schedule(turbine, c: Control, rotor: RotorOptions, threads: int = 1, source: Path | None = None):
    """(controller schedule, operating schedule, disk) tuned as the strategy asks, for the
    case's rotor options (discretisation, blade geometry, inflow model: the schedule is
    steady, so the inflow and unsteady airfoil models only join the disk the time loop
    runs); ``threads`` the
    disk the time loop runs is solved on (an execution choice: same results)."""
    params = strategy_parameters(c)
    tuning = {} if params is None else dict(pitch_tuning=(params.pitch_omega, params.pitch_zeta),
                                            torque_tuning=(params.torque_omega, params.torque_zeta),
                                            near_rated_fit=(params.gain_fit_low, params.gain_fit_high))
    try:
        cs, schedule, disk = control_schedule(turbine, rotor.n_radial, rotor.n_azimuth, blade_geometry=rotor.blade,
                                              **tuning)
    except ControlError as exc:  # a tuning the schedule cannot take: named with the case file
        raise InputFileError(source, f"control: {exc}") from None
    disk = disk.with_inflow(DynamicInflow(rotor.inflow, rotor.tau1)).with_airfoil(UnsteadyAirfoil(rotor.unsteady_aero))
    return cs, schedule, disk.with_threads(threads)


def build_controller(c: Control, dt: float, turbine, schedule, source: Path | None):
    """The controller of a case: the paper's family, ROSCO (default DISCON: the UMaineSemi
    one shipped with rosco) or a user's class."""
    if c.strategy == "rosco":
        from fowtsim.control.rosco_bridge import RoscoController

        discon = Path(c.discon) if c.discon else umaine_semi_dir() / "IEA-15-240-RWT-UMaineSemi_DISCON.IN"
        if c.discon and not discon.is_absolute() and source is not None:
            discon = Path(source).parent / discon
        check_discon(require_file(discon, "DISCON.IN (control.discon)"))
        return RoscoController(discon, dt, turbine.drivetrain.gearbox_ratio,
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
    return PaperController(turbine, schedule, strategy_parameters(c), dt)


def initial_operating_point(schedule, turbine, mean_speed: float):
    """The steady operating point the runs start from (the mean wind clipped to the
    operating range)."""
    lim = turbine.limits
    return schedule.operating_point(min(max(mean_speed, lim.cut_in_wind_speed), lim.cut_out_wind_speed))
