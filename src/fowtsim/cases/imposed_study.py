"""Imposed platform motion in steady wind (paper Fig. 14, Section 4.2.1): the thrust
against the hub velocity for each control strategy, and the aerodynamic damping (the
thrust in phase with the hub velocity, the ellipse's slope); and the rotor's damping
matrix over several platform DOFs (:func:`rotor_damping_matrix`), whose cross terms couple
modes that share a frequency (the hull's roll and pitch)."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
import xarray as xr

from fowtsim.cases.control_study import control_schedule
from fowtsim.control.strategies import PaperController, strategy
from fowtsim.errors import ModelError
from fowtsim.model.choices import DOF_NAMES
from fowtsim.model.turbine import Turbine
from fowtsim.post.damping import harmonic_damping
from fowtsim.sim.floating import harmonic_motion, imposed_motion
from fowtsim.sim.state import ROTOR_LOAD_CHANNELS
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


LOAD_CHANNELS = tuple(c.name for c in ROTOR_LOAD_CHANNELS)  # the rotor's loads by DOF, kN and kN m


@dataclass
class RotorDampingMatrix:
    """The rotor's loads on the platform against imposed harmonic motion of several DOFs
    at one frequency, with the controller in the loop.

    ``damping[i, j]``: minus the rotor's load on DOF i in phase with the velocity of DOF j,
    per unit of that velocity [N s/m, N s, N m s/rad, N m s] (positive on the diagonal
    when the rotor damps that DOF); ``stiffness[i, j]``: the part in phase with the
    displacement, k - m w^2 [N/m, N/rad, N m/rad]. Loads about the platform's reference
    point, inertial axes (:data:`fowtsim.sim.state.ROTOR_LOAD_CHANNELS`)."""

    wind_speed: float
    strategy: str
    dofs: tuple[str, ...]
    frequency: float  # Hz
    damping: np.ndarray
    stiffness: np.ndarray

    def modal_damping_ratios(self, mass: np.ndarray) -> np.ndarray:
        """Damping ratios the rotor adds to the modes of DOFs that share one natural
        frequency (the hull's roll and pitch): the eigenvalues of M^-1/2 C M^-1/2 / (2 w),
        with ``mass`` the (n, n) inertia of those DOFs (rigid body plus added mass, in the
        same units as the matrix). Real parts, ascending; a negative one is a coupled mode
        the rotor drives however the DOFs are damped one by one."""
        m = np.asarray(mass, float)
        n = len(self.dofs)
        if m.shape != (n, n):
            raise ModelError(f"mass must be ({n}, {n}) for DOFs {self.dofs}, got {m.shape}")
        vals, vecs = np.linalg.eigh(0.5 * (m + m.T))
        if not np.all(vals > 0):
            raise ModelError("mass must be positive definite")
        root_inv = vecs @ np.diag(vals ** -0.5) @ vecs.T
        w = 2 * np.pi * self.frequency
        return np.sort(np.linalg.eigvals(root_inv @ self.damping @ root_inv).real / (2 * w))


def rotor_damping_matrix(turbine: Turbine, wind_speed: float, strategy_name: str = "modified", *,
                         dofs: tuple[str, ...] = ("roll", "pitch"), frequency: float = 0.036,
                         amplitudes: dict[str, float] | None = None, about_height: float = COM_HEIGHT,
                         dt: float = 0.1, cycles: int = 12, parameters: dict | None = None,
                         max_pitch_rate_deg: float | None = None,
                         rotor: tuple[int, int] = (50, 36)) -> RotorDampingMatrix:
    """Impose each DOF of ``dofs`` in turn (A sin(2 pi f t), rotations about the point
    ``about_height`` on the centreline, the paper's CoM by default) on the rotor and the
    controller in steady uniform wind, and fit the rotor's loads on every DOF against
    that DOF's velocity and displacement over the cycles after the fourth.

    ``amplitudes``: per DOF [m or rad]; default 1 m and 1 deg (the paper's Fig. 14).
    ``parameters``: the strategy's parameters (:class:`StrategyParameters`); the pitch and
    torque tuning enter the schedule. ``max_pitch_rate_deg``: None keeps the turbine's.
    ``rotor``: the disk's N_r, N_theta.
    """
    for d in dofs:
        if d not in DOF_NAMES:
            raise ModelError(f"dofs must be among {DOF_NAMES}, got {d!r}")
    if len(set(dofs)) != len(dofs) or not dofs:
        raise ModelError(f"dofs must be distinct and at least one, got {dofs}")
    params = dict(parameters or {})
    if max_pitch_rate_deg is not None:
        params["max_pitch_rate"] = np.deg2rad(max_pitch_rate_deg)
    chosen = strategy(strategy_name, **params)
    schedule, steady, disk = control_schedule(turbine, rotor[0], rotor[1],
                                              pitch_tuning=(chosen.pitch_omega, chosen.pitch_zeta),
                                              torque_tuning=(chosen.torque_omega, chosen.torque_zeta),
                                              near_rated_fit=(chosen.gain_fit_low, chosen.gain_fit_high))
    wind = steady_field(wind_speed, turbine.rotor.hub_height)
    start = steady.operating_point(wind_speed)
    n = len(dofs)
    damping, stiffness = np.zeros((n, n)), np.zeros((n, n))
    for j, dof in enumerate(dofs):
        k = DOF_NAMES.index(dof)
        amplitude = (amplitudes or {}).get(dof, 1.0 if k < 3 else np.deg2rad(1.0))
        q, v = harmonic_motion(dof, amplitude, frequency, int(round(cycles / frequency / dt)), dt,
                               about_height=about_height)
        controller = PaperController(turbine, schedule, chosen, dt)
        ds = imposed_motion(turbine, disk, wind, controller, q, v, dt, start.rotor_speed, start.pitch,
                            start.generator_torque)
        t = ds.time.values
        for i, other in enumerate(dofs):
            load = ds[LOAD_CHANNELS[DOF_NAMES.index(other)]].values * 1e3
            damping[i, j], stiffness[i, j] = harmonic_damping(t, load, v[:, k], frequency, start=4 / frequency)
    return RotorDampingMatrix(float(wind_speed), strategy_name, tuple(dofs), float(frequency), damping, stiffness)
