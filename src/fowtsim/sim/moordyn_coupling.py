"""MoorDyn lines in a Python-stepped time loop (the platform alone and the floating
turbine use this one coupling): MoorDyn is advanced to each step's predicted state and its
load on the platform enters through the external-load table of the compiled step, held
over the step like the other loads computed once per step."""

from __future__ import annotations

import numpy as np

from fowtsim.errors import ModelError
from fowtsim.sim.integrators import AB, abm_predict


class MoorDynCoupling:
    """The lines of ``mooring`` (a :class:`fowtsim.model.platform.MooringSystem`) in MoorDyn,
    stepped at ``dt_mooring`` inside each coupling step."""

    def __init__(self, mooring, dt_mooring: float, platform_name: str = "platform"):
        from fowtsim.mooring.moordyn_bridge import MoorDynMooring

        if mooring is None:
            raise ModelError(f"{platform_name} has no mooring lines for MoorDyn")
        self.lines = MoorDynMooring(mooring, dt_mooring=dt_mooring)
        self._y_pred: np.ndarray | None = None

    def start(self, y: np.ndarray, external: np.ndarray) -> None:
        """Initialise the lines at the state y (pose, rates first); their load joins
        ``external[0]`` (the first derivative sees the lines)."""
        external[0] += self.lines.initialise(y[:6], y[6:12])

    def before_step(self, n: int, dt: float, state, external: np.ndarray) -> None:
        """Advance the lines over step n -> n + 1 to the predicted state of ``state``
        (:class:`fowtsim.sim.platform.PlatformState`); their load joins ``external[n + 1]``."""
        if self._y_pred is None or self._y_pred.size != state.y.size:
            self._y_pred = np.empty(state.y.size)
        abm_predict(state.y, state.f_hist, int(state.counters[0]), dt, AB, self._y_pred)
        external[n + 1] += self.lines.step(self._y_pred[:6], self._y_pred[6:12], n * dt, dt)

    def fairlead_tensions(self) -> np.ndarray:
        return self.lines.fairlead_tensions()

    def close(self) -> None:
        self.lines.close()
