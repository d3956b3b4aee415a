"""The quasi-static mooring system: every line a catenary, fairlead loads summed about
the platform reference point (Eq. 1, F_moor)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from fowtsim._numerics import njit, rotation_xyz
from fowtsim._numerics.wrench import add_force
from fowtsim.errors import ModelError, SimulationError
from fowtsim.model.platform import MooringSystem
from fowtsim.mooring.catenary import solve_catenary


@dataclass(frozen=True, eq=False)
class QuasiStaticLines:
    """Lines packed for :func:`mooring_force`: anchors (n, 3) inertial, fairleads (n, 3)
    body frame, and per line [L, EA, w, C_B]."""

    anchor: np.ndarray
    fairlead: np.ndarray
    properties: np.ndarray

    @property
    def n_lines(self) -> int:
        return int(self.anchor.shape[0])

    @staticmethod
    def empty() -> QuasiStaticLines:
        return QuasiStaticLines(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros((0, 4)))

    @staticmethod
    def from_system(system: MooringSystem, water_density: float, gravity: float) -> QuasiStaticLines:
        props = []
        for line in system.lines:
            t = line.line_type
            w = t.wet_weight(water_density, gravity)
            if w <= 0:
                raise ModelError(f"mooring line type {t.name} floats (wet weight {w:.1f} N/m): "
                                 "a catenary needs a sinking line")
            props.append([line.unstretched_length, t.axial_stiffness, w, t.seabed_friction])
        return QuasiStaticLines(
            anchor=np.array([l.anchor for l in system.lines], float),
            fairlead=np.array([l.fairlead for l in system.lines], float),
            properties=np.array(props, float),
        )

    def warm_start(self) -> np.ndarray:
        """(n, 2) last (H, V) per line; zeros mean a cold start."""
        return np.zeros((self.n_lines, 2))

    def loads(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Force/moment (6,) and fairlead tensions (n,) for pose q (Python entry)."""
        out = np.zeros(6)
        tension = np.zeros(self.n_lines)
        rot = np.empty((3, 3))
        rotation_xyz(q[3], q[4], q[5], rot)
        ok = mooring_force(np.asarray(q, float), rot, self.anchor, self.fairlead, self.properties,
                           self.warm_start(), tension, np.empty(6), out)
        if not ok:
            raise SimulationError(f"a mooring line did not converge at pose {q}")
        return out, tension


@njit
def mooring_force(q, rot, anchor, fairlead, properties, hv, tension, work, out):
    """Add the fairlead loads of all lines to ``out`` (6,); update the warm start ``hv``
    (n, 2) and the fairlead tensions (n,). Returns False if a line failed to converge."""
    ok = True
    for i in range(anchor.shape[0]):
        converged, px, py, pz, fx, fy, fz = _line_force(i, q, rot, anchor, fairlead, properties, hv, tension, work)
        ok = ok and converged
        add_force(out, px, py, pz, fx, fy, fz)
    return ok


@njit
def mooring_line_forces(q, rot, anchor, fairlead, properties, hv, tension, work, lines):
    """Each line's fairlead load as :func:`mooring_force` makes it, with the fairlead:
    ``lines[i] = (px, py, pz, fx, fy, fz)`` (n, 6), for
    :func:`fowtsim._numerics.wrench.add_forces` to sum (the same sums bit for bit); the
    same updates of ``hv`` and ``tension``, the same result."""
    ok = True
    for i in range(anchor.shape[0]):
        converged, lines[i, 0], lines[i, 1], lines[i, 2], lines[i, 3], lines[i, 4], lines[i, 5] = _line_force(
            i, q, rot, anchor, fairlead, properties, hv, tension, work)
        ok = ok and converged
    return ok


@njit(inline="always")
def _line_force(i, q, rot, anchor, fairlead, properties, hv, tension, work):
    """Line i's catenary at pose q (warm from ``hv``, which it updates, as ``tension``):
    (converged, px, py, pz, fx, fy, fz), the fairlead about the reference point and the
    line's pull on it in the inertial axes."""
    ok = True
    px = rot[0, 0] * fairlead[i, 0] + rot[0, 1] * fairlead[i, 1] + rot[0, 2] * fairlead[i, 2]
    py = rot[1, 0] * fairlead[i, 0] + rot[1, 1] * fairlead[i, 1] + rot[1, 2] * fairlead[i, 2]
    pz = rot[2, 0] * fairlead[i, 0] + rot[2, 1] * fairlead[i, 1] + rot[2, 2] * fairlead[i, 2]
    dx = q[0] + px - anchor[i, 0]
    dy = q[1] + py - anchor[i, 1]
    zf = q[2] + pz - anchor[i, 2]
    xf = math.sqrt(dx * dx + dy * dy)
    h, v, it = solve_catenary(xf, zf, properties[i, 0], properties[i, 1], properties[i, 2],
                              properties[i, 3], hv[i, 0], hv[i, 1], work)
    if it < 0:
        ok = False
        h, v, it = solve_catenary(xf, zf, properties[i, 0], properties[i, 1], properties[i, 2],
                                  properties[i, 3], -1.0, 0.0, work)
        if it >= 0:
            ok = True
    hv[i, 0] = h
    hv[i, 1] = v
    tension[i] = math.sqrt(h * h + v * v)
    cx = dx / xf if xf > 0.0 else 0.0
    cy = dy / xf if xf > 0.0 else 0.0
    return ok, px, py, pz, -h * cx, -h * cy, -v


def mooring_stiffness(lines: QuasiStaticLines, q0: np.ndarray | None = None,
                      step: np.ndarray | None = None) -> np.ndarray:
    """Linearised 6x6 stiffness -dF/dq of the mooring about pose q0 (central differences)."""
    q0 = np.zeros(6) if q0 is None else np.asarray(q0, float)
    step = np.array([0.1, 0.1, 0.1, 1e-3, 1e-3, 1e-3]) if step is None else step
    k = np.zeros((6, 6))
    for j in range(6):
        dq = np.zeros(6)
        dq[j] = step[j]
        fp, _ = lines.loads(q0 + dq)
        fm, _ = lines.loads(q0 - dq)
        k[:, j] = -(fp - fm) / (2 * step[j])
    return k
