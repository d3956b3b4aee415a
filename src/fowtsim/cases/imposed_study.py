"""Imposed platform motion in steady wind (paper Fig. 14, Section 4.2.1): the thrust
against the hub velocity for each control strategy, and the aerodynamic damping (the
thrust in phase with the hub velocity, the ellipse's slope)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from fowtsim.cases.control_study import control_schedule
from fowtsim.control.strategies import PaperController, strategy
from fowtsim.model.turbine import Turbine
from fowtsim.post.damping import harmonic_damping
from fowtsim.sim.floating import harmonic_motion, imposed_motion
from fowtsim.wind.field import steady_field

# the paper's Fig. 14: surge 1 m at 0.1 Hz, pitch 1 deg at 0.036 Hz about the system's CoM
PAPER_MOTIONS = (("surge", 1.0, 0.1), ("pitch", np.deg2rad(1.0), 0.036))
PAPER_STRATEGIES = ("baseline", "const_kbeta", "modified")
COM_HEIGHT = -1.67  # m, Table 1: the CoM below the still-water level


@dataclass
class ImposedMotionStudy:
    wind_speed: float
    rotor_damping: float  # N s/m: the rotor's own dF/dV at fixed speed and pitch
    damping: dict[tuple[str, str], float] = field(default_factory=dict)  # (dof, strategy) -> N s/m
    runs: dict[tuple[str, str], xr.Dataset] = field(default_factory=dict)
    frequency: dict[str, float] = field(default_factory=dict)


def imposed_motion_study(turbine: Turbine, wind_speed: float = 12.0, *, motions=PAPER_MOTIONS,
                         strategies=PAPER_STRATEGIES, dt: float = 0.05, cycles: int = 12,
                         max_pitch_rate_deg: float = 8.0, dynamic_inflow: bool = False) -> ImposedMotionStudy:
    """Run every (motion, strategy) pair; the damping is fitted over the cycles after the
    fourth (the ramp-in and the controller's transient gone)."""
    schedule, steady, disk = control_schedule(turbine)
    if dynamic_inflow:
        from fowtsim.aero.dynamic_inflow import DynamicInflow

        disk = disk.with_inflow(DynamicInflow("dynamic"))
    wind = steady_field(wind_speed, turbine.rotor.hub_height)
    start = steady.operating_point(wind_speed)
    study = ImposedMotionStudy(wind_speed, float(start.dthrust_dv))
    for dof, amplitude, frequency in motions:
        q, v = harmonic_motion(dof, amplitude, frequency, int(round(cycles / frequency / dt)), dt,
                               about_height=COM_HEIGHT)
        study.frequency[dof] = frequency
        for name in strategies:
            controller = PaperController(turbine, schedule, strategy(name, max_pitch_rate=np.deg2rad(max_pitch_rate_deg)),
                                         dt)
            ds = imposed_motion(turbine, disk, wind, controller, q, v, dt, start.rotor_speed, start.pitch,
                                start.generator_torque)
            c, _ = harmonic_damping(ds.time.values, ds.RotFxi.values * 1e3, ds.HubTVxi.values, frequency,
                                    start=4 / frequency)
            study.damping[(dof, name)] = float(c)
            study.runs[(dof, name)] = ds
    return study
