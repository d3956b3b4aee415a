"""A floating-turbine case stepped from Python, for control research::

    import fowtsim
    sim = fowtsim.Simulation("examples/floating/table5_regular_12mps_modified.yaml")
    while sim.time < 200.0:
        sim.step()                               # the case's controller acts
    sim.command(pitch=0.12)                      # or override it for the next step [rad]
    sim.run_until(300.0)
    print(sim.channels["PtfmPitch"], sim.state[4])
    ds = sim.results()                           # the same Dataset as fowtsim.simulate

Every step is the compiled coupled step of the time loop (the same numbers as
``fowtsim.simulate`` for the same case); the controller of the case runs from Python after
it, so ``command`` can replace its pitch and torque for one step.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import xarray as xr

from fowtsim.cases.floating_runs import build_floating, run_start
from fowtsim.cases.schema import FloatingTurbineCase, load_case
from fowtsim.errors import InputError
from fowtsim.model.platform import DOF_NAMES
from fowtsim.sim.state import FLOATING_ROTOR_CHANNELS, PLATFORM_CHANNELS

STATE_NAMES = (*DOF_NAMES, *(f"{d}_rate" for d in DOF_NAMES), "rotor_speed")


class Simulation:
    """A floating-turbine case (a case object or a case-file path) ready to step."""

    def __init__(self, case: FloatingTurbineCase | str | Path, source: str | Path | None = None):
        from fowtsim.sim.stepper import FloatingStepper

        if isinstance(case, (str, Path)):
            source = Path(case)
            case = load_case(case)
        if not isinstance(case, FloatingTurbineCase):
            raise InputError(f"{source or 'case'}: the step API runs floating-turbine cases, "
                             f"got kind {getattr(case, 'kind', type(case).__name__)!r}")
        self.case = case
        self._sim, op = build_floating(case, None if source is None else Path(source))
        q0, external, self._meta = run_start(case, self._sim, op)
        run, self._meta = self._sim.prepare(op.rotor_speed, op.pitch, op.generator_torque, q0=q0,
                                            external_force=external, meta=self._meta)
        self._stepper = FloatingStepper(self._sim, run, op.pitch, op.generator_torque)

    @property
    def dt(self) -> float:
        return self._sim.platform.dt

    @property
    def duration(self) -> float:
        return self._sim.platform.n_steps * self.dt

    @property
    def time(self) -> float:
        return self._stepper.time

    @property
    def finished(self) -> bool:
        return self._stepper.finished

    @property
    def state(self) -> np.ndarray:
        """A copy of the state (13,): xi [m, rad], xi' [m/s, rad/s], rotor speed [rad/s]
        (names in :data:`STATE_NAMES`)."""
        return self._stepper.run.state.y.copy()

    @property
    def channels(self) -> dict[str, float]:
        """The latest value of every platform and rotor channel, in its output unit."""
        rec = self._stepper.run.records
        k = self._stepper.steps_done
        out = {c.name: float(rec.y[k, c.index] * c.scale) for c in PLATFORM_CHANNELS}
        out.update({c.name: float(rec.rotor[k, c.index] * c.scale) for c in FLOATING_ROTOR_CHANNELS})
        return out

    @property
    def commands(self) -> tuple[float, float]:
        """(pitch [rad], generator torque [N m]) for the next step."""
        return self._stepper.pitch, self._stepper.torque

    def command(self, pitch: float | None = None, torque: float | None = None) -> None:
        """Pitch [rad] and/or generator torque [N m] for the next step, instead of the
        controller's; the controller goes on from the measurements that follow."""
        for name, value in (("pitch", pitch), ("torque", torque)):
            if value is not None and not np.isfinite(value):
                raise InputError(f"command {name} must be finite, got {value}")
        self._stepper.command(pitch, torque)

    def step(self, n: int = 1) -> None:
        """Advance n steps (dt each)."""
        for _ in range(int(n)):
            self._stepper.step()

    def run_until(self, time: float) -> None:
        """Advance to the last step at or before ``time`` [s] (at most the duration)."""
        if not np.isfinite(time):
            raise InputError(f"run_until needs a finite time, got {time}")
        target = min(int(np.floor(time / self.dt + 1e-9)), self._sim.platform.n_steps)
        while self._stepper.steps_done < target:
            self._stepper.step()

    def results(self) -> xr.Dataset:
        """The channels of the steps done so far (the Dataset of ``fowtsim.simulate``)."""
        return self._stepper.dataset(self._meta)

    def close(self) -> None:
        self._stepper.close()
        if hasattr(self._sim.controller, "close"):
            self._sim.controller.close()

    def __enter__(self) -> Simulation:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
