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

from fowtsim._numerics import njit
from fowtsim.aero.rotor import BemtState, RotorDisk
from fowtsim.aero.steady import shaft_to_inertial
from fowtsim.control import controller as ck
from fowtsim.control.strategies import PaperController
from fowtsim.model.turbine import Turbine
from fowtsim.sim.rotor import ROTOR_CHANNELS, body_sector_points, check_wind_signal, disk_area_weights, rotor_aero_step
from fowtsim.wind.field import WindField, sample_work

@njit
def fixed_loop(n_steps, dt, omega0, inertia, gear, efficiency, hub_signal_weight, aero, work_arrays,
               grid, table, param, cstate, out):
    """The compiled loop with the paper's controller; ``aero`` and ``work_arrays`` are the
    packed arguments of :func:`fixed_aero_step`. Returns the number of steps recorded."""
    cmd = np.zeros(4)
    omega = omega0
    f_prev = 0.0
    hub = work_arrays[-1]
    for n in range(n_steps + 1):
        pitch = cstate[ck.S_PITCH]
        torque = cstate[ck.S_TORQUE]
        hh, ra = rotor_aero_step(n * dt, omega, pitch, *aero, n > 0, *work_arrays)
        signal = hub_signal_weight * hh + (1.0 - hub_signal_weight) * ra
        _record(out, n, omega, pitch, torque, efficiency, gear, hub, hh, ra)
        if not np.isfinite(hub[3]) or not (omega > 0.0) or omega > 10.0:
            return n
        # the controller sees this step's measurements; its commands act from the next step
        ck.controller_step(omega, signal, 0.0, grid, table, param, cstate, cmd)
        out[n, 8] = cmd[2]
        f = (hub[3] - gear * torque) / inertia
        omega, f_prev = _advance(omega, f, f_prev, dt, n)
    return n_steps + 1


@njit
def _record(out, n, omega, pitch, torque, efficiency, gear, hub, hh, ra):
    out[n, 0] = omega
    out[n, 1] = pitch
    out[n, 2] = torque
    out[n, 3] = efficiency * torque * gear * omega
    out[n, 4] = hub[0]
    out[n, 5] = hub[3]
    out[n, 6] = hh
    out[n, 7] = ra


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
    controller: PaperController
    dt: float
    wind_signal: str = "rotor_average"

    def __post_init__(self) -> None:
        check_wind_signal(self.wind_signal)
        rotor = self.turbine.rotor
        self.wind.check_covers(0.0, rotor.hub_height, rotor.tip_radius)
        rot = shaft_to_inertial(rotor.shaft_tilt)
        apex = np.array([rotor.apex_offset[0], 0.0, rotor.hub_height])
        self.sector_xyz = body_sector_points(self.disk.sector_positions(), rot, apex)  # (3, n) inertial
        self.hub_point = apex
        self.rotation = rot
        self.area_weights = disk_area_weights(self.disk.r, self.disk.dr, self.disk.n_azimuth)

    def _packed(self):
        d, rotor, f = self.disk, self.turbine.rotor, self.wind
        state = BemtState.empty(d)
        aero = (*f.kernel_args(), self.sector_xyz, np.zeros_like(self.sector_xyz),
                self.hub_point.reshape(3, 1).copy(), self.rotation, self.area_weights,
                d.r, d.dr, d.chord, d.twist, d.sigma_p, d.c_tip, d.c_hub, d.e_n, d.e_t, d.e_s,
                float(rotor.n_blades), rotor.air_density, d.polars.cl, d.polars.cd, d.polars.alpha0,
                d.polars.inv_dalpha, state.phi, state.slope)
        n_pts = self.sector_xyz.shape[1]
        work = (state.sectors, state.work, np.empty((n_pts, 3)), *sample_work(n_pts), np.empty((1, 3)),
                *sample_work(1),
                np.empty((d.n_radial, d.n_azimuth, 3)), np.zeros(6))
        return aero, work

    def run(self, duration: float, rotor_speed: float, pitch: float, torque: float) -> xr.Dataset:
        """Simulate ``duration`` seconds from the given initial rotor speed [rad/s], pitch
        [rad] and generator torque [N m]. Raises RuntimeError on a runaway rotor.

        The paper's controller runs inside the compiled loop; any other controller (a
        user's Python object, ROSCO) is stepped from Python with the same aero step.
        """
        n_steps = int(round(duration / self.dt))
        out = np.full((n_steps + 1, 9), np.nan)
        aero, work = self._packed()
        drive = self.turbine.drivetrain
        hub_weight = 1.0 if self.wind_signal == "hub" else 0.0
        self.controller.reset(0.0, rotor_speed, pitch, torque)
        if isinstance(self.controller, PaperController):
            grid, table, param, cstate = self.controller.packed()
            done = fixed_loop(n_steps, self.dt, float(rotor_speed), self.turbine.rotor_inertia,
                              drive.gearbox_ratio, drive.generator_efficiency, hub_weight, aero, work,
                              grid, table, param, cstate, out)
        else:
            done = self._python_loop(n_steps, float(rotor_speed), pitch, torque, hub_weight, aero, work, out)
        t = np.arange(n_steps + 1) * self.dt
        if done < n_steps + 1:
            raise RuntimeError(f"rotor run away or non-finite loads at t = {done * self.dt:.2f} s "
                               f"(rotor speed {out[done, 0]:.4f} rad/s)")
        data = {name: (("time",), out[:, k] * scale, {"units": units, "long_name": long})
                for k, (name, units, long, scale) in enumerate(ROTOR_CHANNELS)}
        ds = xr.Dataset(data, coords={"time": ("time", t, {"units": "s"})})
        name = getattr(getattr(self.controller, "params", None), "name", type(self.controller).__name__)
        ds.attrs.update(turbine=self.turbine.name, strategy=name, wind_signal=self.wind_signal, dt=self.dt,
                        n_radial=self.disk.n_radial, n_azimuth=self.disk.n_azimuth)
        return ds

    def _python_loop(self, n_steps, omega, pitch, torque, hub_weight, aero, work, out) -> int:
        drive = self.turbine.drivetrain
        inertia, gear, eff = self.turbine.rotor_inertia, drive.gearbox_ratio, drive.generator_efficiency
        hub = work[-1]
        f_prev = 0.0
        for n in range(n_steps + 1):
            t = n * self.dt
            hh, ra = rotor_aero_step(t, omega, pitch, *aero, n > 0, *work)
            _record(out, n, omega, pitch, torque, eff, gear, hub, hh, ra)
            if not np.isfinite(hub[3]) or not omega > 0.0 or omega > 10.0:
                return n
            signal = hub_weight * hh + (1.0 - hub_weight) * ra
            new_pitch, new_torque = self.controller.step(t, omega, signal, 0.0, pitch, torque)
            out[n, 8] = signal
            f = (hub[3] - gear * torque) / inertia
            omega, f_prev = _advance(omega, f, f_prev, self.dt, n)
            pitch, torque = float(new_pitch), float(new_torque)
        return n_steps + 1
