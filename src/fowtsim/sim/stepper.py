"""The floating turbine advanced one step at a time from Python: the path of a controller
without compiled arrays (a user's class) and of MoorDyn lines, and the step API of
:class:`fowtsim.cases.simulation.Simulation` for control research. The controller gets
the :class:`fowtsim.control.interface.Measurements` of the new state.

Each :meth:`FloatingStepper.step` is the compiled :func:`fowtsim.sim.floating.floating_step`
(the same ABM4 step as the compiled loop), MoorDyn advanced to the predicted state before
it, then the controller's ``step`` with the new measurements; commands given with
:meth:`FloatingStepper.command` replace the controller's for the next step.
"""

from __future__ import annotations

import xarray as xr

from fowtsim.control.interface import Measurements
from fowtsim.sim.floating import FloatingTurbine, floating_step
from fowtsim.sim.moordyn_coupling import MoorDynCoupling
from fowtsim.sim.state import C_WIND_OP, OMEGA


class FloatingStepper:
    """Steps the run ``run`` (from :meth:`FloatingTurbine.prepare`) of ``sim`` from the
    commands (pitch [rad], generator torque [N m]) it starts with."""

    def __init__(self, sim: FloatingTurbine, run, pitch: float, torque: float):
        self.sim, self.run = sim, run
        self.pitch, self.torque = float(pitch), float(torque)
        self.steps_done = 0
        self._override: tuple[float | None, float | None] | None = None
        self.moordyn = None
        model = sim.platform
        if model.mooring_model == "moordyn":
            self.moordyn = MoorDynCoupling(model.platform.mooring, sim.moordyn_dt, f"platform {model.platform.name}")
            external = run.forcing.external.copy()
            self.moordyn.start(run.state.y, external)
            self.run = run = run._replace(forcing=run.forcing._replace(external=external))
            run.records.tension[0] = self.moordyn.fairlead_tensions()
        sim._initial(run, self.pitch, self.torque)

    @property
    def time(self) -> float:
        return self.steps_done * self.sim.platform.dt

    @property
    def finished(self) -> bool:
        return self.steps_done >= self.sim.platform.n_steps

    def command(self, pitch: float | None = None, torque: float | None = None) -> None:
        """Commands [rad, N m] for the next step instead of the controller's (None: the
        controller's)."""
        self._override = (pitch, torque)

    def step(self) -> None:
        """One step; raises :class:`fowtsim.sim.platform.SimulationUnstable` if the run
        fails, and ``RuntimeError`` past the end."""
        sim, run = self.sim, self.run
        model = sim.platform
        n, dt = self.steps_done, model.dt
        if n >= model.n_steps:
            raise RuntimeError(f"the run ends at t = {model.n_steps * dt:g} s")
        if self._override is not None:
            pitch, torque = self._override
            self.pitch = self.pitch if pitch is None else float(pitch)
            self.torque = self.torque if torque is None else float(torque)
            self._override = None
        st, rec = run.state, run.records
        if self.moordyn is not None:
            self.moordyn.before_step(n, dt, st, run.forcing.external)
        status, hh, ra, xdot = floating_step(n, dt, st, self.pitch, self.torque, run.forcing, run.platform,
                                             run.rotor, run.drive, run.work, rec, run.rotor.disk)
        if self.moordyn is not None:
            rec.tension[n + 1] = self.moordyn.fairlead_tensions()
        self.steps_done = n + 1
        if status:
            sim._fail(status, n + 1, st.y)
        y, acc = st.y, st.f_hist[0]  # the newest derivative: the nacelle accelerations
        command = sim.controller.step(Measurements(
            time=(n + 1) * dt, rotor_speed=y[OMEGA], generator_speed=y[OMEGA] * run.drive.gear, pitch=self.pitch,
            torque=self.torque, wind_signal=hh if sim.wind_signal == "hub" else ra, hub_wind=hh,
            rotor_average_wind=ra, hub_velocity=xdot, fore_aft_acceleration=acc[6] + sim.apex_body[2] * acc[10],
            rotational_acceleration=acc[10], platform_pitch=y[4], platform_pitch_rate=y[10]))
        self.pitch, self.torque = command.collective_pitch, command.torque
        rec.rotor[n + 1, C_WIND_OP] = sim.controller.operating_point_wind

    def dataset(self, meta: dict) -> xr.Dataset:
        """The channels of the steps done so far."""
        return self.sim._dataset(self.run.records, self.steps_done, meta)

    def close(self) -> None:
        if self.moordyn is not None:
            self.moordyn.close()
            self.moordyn = None
