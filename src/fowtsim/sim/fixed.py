"""The bottom-fixed turbine in the time domain: the rotor equation (Eq. 9) with the BEMT
over the N_r x N_theta disk, the wind field and the paper's controller, in one compiled
loop.

Each step t_n: wind at the sector points (frozen field, tilted coned rotor on a fixed
tower), the BEMT at (Omega_n, beta_n) gives thrust and aerodynamic torque; the
controller turns (Omega_n, wind signal) into the commands held over the next step;
Omega is advanced with Adams-Bashforth 2 (one BEMT solve per step: the rotor time
constant, I_r / |dtau/dOmega| of tens of seconds, is far longer than the step). The wind
signal is the hub-point wind (HHwind) or the disk average of Eq. (33) over the same
sectors (RAwind; sector radii along the coned blade, area weights r_i dr dtheta).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr

from fowtsim._numerics import borrowed, njit
from fowtsim.aero.dynamic_inflow import inflow_tau1
from fowtsim.aero.rotor import RotorDisk
from fowtsim.aero.steady import shaft_to_inertial
from fowtsim.control.interface import Controller, Measurements, as_controller
from fowtsim.model.turbine import Turbine
from fowtsim.sim.control import compiled_controller, controller_command, current_commands
from fowtsim.sim.platform import SimulationUnstable
from fowtsim.sim.rotor import Drivetrain, check_wind_signal, record_rotor, rotor_aero_step, rotor_arrays
from fowtsim.sim.state import (C_WIND_OP, LOOP_STATUS, N_ROTOR_RECORD, ROTOR_CHANNELS, channel_variables,
                             rotor_channels)
from fowtsim.sim.structure import structural_channels
from fowtsim.wind.field import WindField

@njit
def fixed_loop(n_steps, dt, omega0, drive, hub_signal_weight, rotor, controller, out):
    """The compiled loop with the paper's controller; ``rotor`` is the
    :class:`fowtsim.sim.rotor.RotorArrays` of the rotor at rest, ``drive`` its
    :class:`fowtsim.sim.rotor.Drivetrain`, ``controller`` a compiled one
    (:mod:`fowtsim.sim.control`: the paper's or ROSCO). Returns the number of steps
    recorded and the status (0: all ran; else the reason it stopped: 3 the rotor ran away
    or its loads are not finite, 4 the controller failed, 5 it commanded a non-finite pitch
    or torque, caught at the step it appears; :data:`fowtsim.sim.state.LOOP_STATUS`)."""
    rotor, controller, out = borrowed(rotor), borrowed(controller), borrowed(out)  # no reference counts
    inertia, gear, efficiency = drive
    cmd = np.zeros(4)
    omega = omega0
    f_prev = 0.0
    hub = rotor.work.hub
    for n in range(n_steps + 1):
        pitch, torque = current_commands(controller)
        hh, ra = rotor_aero_step(n * dt, omega, pitch, n > 0, rotor)
        signal = hub_signal_weight * hh + (1.0 - hub_signal_weight) * ra
        record_rotor(n, omega, pitch, torque, efficiency, gear, rotor.work, hh, ra, 0.0, inflow_tau1(rotor.inflow), out)
        if not np.isfinite(hub[3]) or not (omega > 0.0) or omega > 10.0:
            return n, 3
        # the controller sees this step's measurements; its commands act from the next step
        if controller_command(controller, n * dt, omega, signal, 0.0, 0.0, 0.0, cmd) < 0:
            return n, 4
        if not (np.isfinite(cmd[0]) and np.isfinite(cmd[1])):
            return n, 5
        out[n, C_WIND_OP] = cmd[2]
        f = (hub[3] - gear * torque) / inertia
        omega, f_prev = _advance(omega, f, f_prev, dt, n)
    return n_steps + 1, 0


@njit
def _advance(omega, f, f_prev, dt, n):
    """Adams-Bashforth 2 for Eq. (9) (Euler on the first step)."""
    if n == 0:
        return omega + dt * f, f
    return omega + dt * (1.5 * f - 0.5 * f_prev), f


@dataclass
class FixedTurbine:
    """A bottom-fixed turbine, its wind and its controller, ready to run."""

    turbine: Turbine
    disk: RotorDisk
    wind: WindField
    controller: Controller  # or an object with the older positional reset/step (as_controller)
    dt: float
    wind_signal: str = "rotor_average"

    def __post_init__(self) -> None:
        check_wind_signal(self.wind_signal)
        rotor = self.turbine.rotor
        self.wind.check_covers(0.0, rotor.hub_height, rotor.tip_radius)
        # a fixed tower: the platform frame is the inertial one, the rotor stays at rest
        self.shaft = shaft_to_inertial(rotor.shaft_tilt)
        self.apex = np.array([rotor.apex_offset[0], 0.0, rotor.hub_height])
        self.controller = as_controller(self.controller)

    def run(self, duration: float, rotor_speed: float, pitch: float, torque: float) -> xr.Dataset:
        """Simulate ``duration`` seconds from the given initial rotor speed [rad/s], pitch
        [rad] and generator torque [N m]. Raises :class:`SimulationUnstable` (a
        SimulationError, with the series up to the failure as ``partial``) on a runaway rotor.

        The paper's controller runs inside the compiled loop; any other controller (a
        user's Python object, ROSCO) is stepped from Python with the same aero step.
        """
        n_steps = int(round(duration / self.dt))
        out = np.full((n_steps + 1, N_ROTOR_RECORD), np.nan)
        rotor = rotor_arrays(self.disk, self.wind, self.shaft, self.apex)
        hub_weight = 1.0 if self.wind_signal == "hub" else 0.0
        gear = self.turbine.drivetrain.gearbox_ratio
        self.controller.reset(Measurements(0.0, rotor_speed, rotor_speed * gear, pitch, torque))
        if compiled_controller(self.controller):
            done, status = fixed_loop(n_steps, self.dt, float(rotor_speed), self.drivetrain(), hub_weight, rotor,
                                      self.controller.packed(), out)
        else:
            done, status = self._python_loop(n_steps, float(rotor_speed), pitch, torque, hub_weight, rotor, out)
        if status != 0:
            # keep the series up to and including the step that failed, marked as failed by
            # the runner (NAME_failed.nc), as the floating turbine does
            rows = min(done + 1, n_steps + 1)
            partial = self._dataset(out[:rows], np.arange(rows) * self.dt)
            raise SimulationUnstable(f"{LOOP_STATUS[status]} at t = {done * self.dt:.2f} s (rotor speed "
                                     f"{out[done, 0] * 30 / np.pi:.4g} rpm)",
                                     done * self.dt, out[done].copy(), partial=partial, step=done)
        return self._dataset(out, np.arange(n_steps + 1) * self.dt)

    def _dataset(self, out: np.ndarray, t: np.ndarray) -> xr.Dataset:
        channels = rotor_channels(ROTOR_CHANNELS, self.disk.inflow.model == "dynamic")
        data = channel_variables(channels, out)
        if self.turbine.structure is not None:
            # the tower on a fixed foundation: the platform frame at rest
            rest = np.zeros((t.size, 6))
            data.update(structural_channels(self.turbine, rest, rest, rest, out, np.ones(t.size), self.shaft,
                                            self.apex))
        ds = xr.Dataset(data, coords={"time": ("time", t, {"units": "s"})})
        name = self.controller.name
        ds.attrs.update(turbine=self.turbine.name, strategy=name, wind_signal=self.wind_signal, dt=self.dt,
                        n_radial=self.disk.n_radial, n_azimuth=self.disk.n_azimuth, inflow=self.disk.inflow.model,
                        blade_geometry=self.disk.geometry, unsteady_aero=self.disk.airfoil.model)
        return ds

    def drivetrain(self) -> Drivetrain:
        drive = self.turbine.drivetrain
        return Drivetrain(float(self.turbine.rotor_inertia), float(drive.gearbox_ratio),
                          float(drive.generator_efficiency))

    def _python_loop(self, n_steps, omega, pitch, torque, hub_weight, rotor, out) -> int:
        inertia, gear, eff = self.drivetrain()
        hub = rotor.work.hub
        f_prev = 0.0
        for n in range(n_steps + 1):
            t = n * self.dt
            hh, ra = rotor_aero_step(t, omega, pitch, n > 0, rotor)
            record_rotor(n, omega, pitch, torque, eff, gear, rotor.work, hh, ra, 0.0, inflow_tau1(rotor.inflow), out)
            if not np.isfinite(hub[3]) or not omega > 0.0 or omega > 10.0:
                return n, 3
            signal = hub_weight * hh + (1.0 - hub_weight) * ra
            command = self.controller.step(Measurements(t, omega, omega * gear, pitch, torque, signal, hh, ra))
            out[n, C_WIND_OP] = self.controller.operating_point_wind
            f = (hub[3] - gear * torque) / inertia
            omega, f_prev = _advance(omega, f, f_prev, self.dt, n)
            pitch, torque = command.collective_pitch, command.torque
        return n_steps + 1, 0
