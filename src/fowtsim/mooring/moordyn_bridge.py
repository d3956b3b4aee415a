"""Dynamic lumped-mass mooring through the ``moordyn`` package (Hall and Goupee 2015).

The fairleads go on one coupled 6-DOF MoorDyn body (this module writes that MoorDyn v2
input itself: it is the protocol of the bridge, as avrSWAP is ROSCO's) whose reference point is the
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

from fowtsim.errors import DependencyError, ModelError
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


def write_moordyn_coupled_body(system: MooringSystem, path: str | Path, *, dt_mooring: float = 0.001,
                               n_segments: int = 50, line_drag=(2.0, 0.4), line_added_mass=(0.82, 0.27),
                               seabed_stiffness: float = 3.0e6, seabed_damping: float = 3.0e5) -> Path:
    """Write a MoorDyn v2 file with the fairleads on one coupled 6-DOF body.

    MoorDyn then returns the six mooring loads about the body reference point for a
    given pose, which is how :mod:`fowtsim.mooring.moordyn_bridge` couples it.
    """
    path = Path(path)
    types = {}
    for line in system.lines:
        types.setdefault(line.line_type.name, line.line_type)
    out = ["--------------------- MoorDyn Input File ------------------------------------",
           "written by fowtsim: fairleads on one coupled body",
           "----------------------- LINE TYPES ------------------------------------------",
           "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx",
           "(-) (m) (kg/m) (N) (N-s/-) (-) (-) (-) (-) (-)"]
    for t in types.values():
        out.append(f"{t.name} {t.diameter:.6g} {t.mass_per_length:.6g} {t.axial_stiffness:.6g} -1.0 0 "
                   f"{line_drag[0]} {line_added_mass[0]} {line_drag[1]} {line_added_mass[1]}")
    out += ["---------------------- BODIES -----------------------------------------------",
            "ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG* I* Volume CdA* Ca*",
            "(#) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)",
            "1 coupled 0 0 0 0 0 0 0 0 0 0 0 0",
            "---------------------- POINTS -----------------------------------------------",
            "ID Attachment X Y Z Mass Volume CdA Ca",
            "(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)"]
    for k, line in enumerate(system.lines):
        ax, ay, az = line.anchor
        fx, fy, fz = line.fairlead
        out.append(f"{2 * k + 1} Fixed {ax:.6f} {ay:.6f} {az:.6f} 0 0 0 0")
        out.append(f"{2 * k + 2} Body1 {fx:.6f} {fy:.6f} {fz:.6f} 0 0 0 0")
    out += ["---------------------- LINES ------------------------------------------------",
            "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs",
            "(#) (name) (#) (#) (m) (-) (-)"]
    for k, line in enumerate(system.lines):
        out.append(f"{k + 1} {line.line_type.name} {2 * k + 1} {2 * k + 2} "
                   f"{line.unstretched_length:.6f} {n_segments} -")
    out += ["---------------------- OPTIONS ----------------------------------------------",
            f"{dt_mooring} dtM", f"{seabed_stiffness} kbot", f"{seabed_damping} cbot",
            f"{system.water_depth} WtrDpth", "1.0 dtIC", "60.0 TmaxIC", "4.0 CdScaleIC",
            "0.001 threshIC",
            "---------------------- OUTPUTS ----------------------------------------------",
            *[f"FairTen{k + 1}" for k in range(len(system.lines))],
            "END", "------------------------- need this line -------------------------------------", ""]
    path.write_text("\n".join(out))
    return path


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
            raise DependencyError(f"the dynamic mooring needs the moordyn package: run `{MOORDYN_INSTALL}`") from None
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
                raise ModelError(f"MoorDyn file {self.input_file} did not give one coupled body")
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
