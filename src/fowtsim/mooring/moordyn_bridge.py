"""Dynamic lumped-mass mooring through the ``moordyn`` package (Hall and Goupee 2015).

The fairleads go on one coupled 6-DOF MoorDyn body whose reference point is the
platform reference point, so MoorDyn returns the six mooring loads directly. MoorDyn
writes its output next to its input file and prints ``t = ...`` on every step, which
its API cannot silence: the input is written to a private work folder and the C
library's stdout is sent to /dev/null around each call.
"""

from __future__ import annotations

import contextlib
import os
import sys
import tempfile
from pathlib import Path

import numpy as np

from fowtsim.model.platform import MooringSystem

MOORDYN_INSTALL = "pip install moordyn"


@contextlib.contextmanager
def _quiet_stdout():
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


class MoorDynMooring:
    """A MoorDyn system with the platform as one coupled body.

    Parameters
    ----------
    system : the lines (anchors, fairleads in the body frame, line types).
    dt_mooring : MoorDyn's internal time step [s].
    work_dir : where MoorDyn's input and output files go (a temporary folder if None).
    """

    def __init__(self, system: MooringSystem, dt_mooring: float = 0.001,
                 work_dir: str | Path | None = None, n_segments: int = 50):
        try:
            import moordyn
        except ImportError:  # pragma: no cover - depends on the environment
            raise RuntimeError(f"the dynamic mooring needs the moordyn package: run `{MOORDYN_INSTALL}`") from None
        from fowtsim.io.moordyn_input import write_moordyn_coupled_body

        self._md = moordyn
        self._tmp = None
        if work_dir is None:
            self._tmp = tempfile.TemporaryDirectory(prefix="fowtsim-moordyn-")
            work_dir = self._tmp.name
        self.work_dir = Path(work_dir)
        self.work_dir.mkdir(parents=True, exist_ok=True)
        self.input_file = write_moordyn_coupled_body(system, self.work_dir / "mooring.dat",
                                                     dt_mooring=dt_mooring, n_segments=n_segments)
        self.n_lines = len(system.lines)
        self._system = None

    def initialise(self, q: np.ndarray, v: np.ndarray | None = None) -> np.ndarray:
        """Create and initialise MoorDyn at pose q (dynamic relaxation); returns the loads."""
        md = self._md
        with _quiet_stdout():
            self._system = md.Create(str(self.input_file))
            if md.NCoupledDOF(self._system) != 6:
                raise RuntimeError(f"MoorDyn file {self.input_file} did not give one coupled body")
            md.Init(self._system, list(map(float, q)), list(map(float, np.zeros(6) if v is None else v)))
        return self.loads()

    def step(self, q: np.ndarray, v: np.ndarray, t: float, dt: float) -> np.ndarray:
        """Advance MoorDyn from t to t + dt with the body reaching (q, v) at t + dt;
        returns the six loads on the body at t + dt."""
        with _quiet_stdout():
            f = self._md.Step(self._system, list(map(float, q)), list(map(float, v)), float(t), float(dt))
        return np.asarray(f, float)

    def loads(self) -> np.ndarray:
        body = self._md.GetBody(self._system, 1)
        return np.asarray(self._md.GetBodyForce(body), float)

    def fairlead_tensions(self) -> np.ndarray:
        return np.array([self._md.GetLineFairTen(self._md.GetLine(self._system, i + 1))
                         for i in range(self.n_lines)])

    def close(self) -> None:
        if self._system is not None:
            with _quiet_stdout():
                self._md.Close(self._system)
            self._system = None
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None

    def __enter__(self) -> MoorDynMooring:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
