"""Morison drag on the submerged members, in strips (Eq. 2, F_drag).

Each strip of length L and diameter D carries f = 1/2 rho Cd D L |u_n| u_n, where u_n
is the part of the relative velocity (wave particle velocity minus the strip's
velocity) normal to the member axis. Strips are the parts of the members below the
still-water level in the undisplaced position; the wave kinematics are taken at
those mean strip positions (HydroDyn's WaveDisp = 0), the structural velocity and
the member orientation follow the instantaneous pose. Inertia (Ca, Cm) is not added:
the potential-flow database already carries added mass and Froude-Krylov/diffraction.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fowtsim._numerics import njit
from fowtsim.model.platform import Member


@dataclass(frozen=True, eq=False)
class DragStrips:
    """Strip centres (n, 3) and unit axes (n, 3) in the body frame, and the
    coefficient 1/2 rho Cd D L (n,) [kg/m]."""

    position: np.ndarray
    axis: np.ndarray
    coefficient: np.ndarray
    member_index: np.ndarray

    @property
    def n_strips(self) -> int:
        return int(self.coefficient.size)

    @staticmethod
    def empty() -> DragStrips:
        return DragStrips(np.zeros((0, 3)), np.zeros((0, 3)), np.zeros(0), np.zeros(0, np.int64))

    @staticmethod
    def from_members(members: tuple[Member, ...], water_density: float,
                     strip_length: float = 2.0) -> DragStrips:
        pos, ax, coef, idx = [], [], [], []
        for m_i, m in enumerate(members):
            a, b = np.asarray(m.end_a, float), np.asarray(m.end_b, float)
            if a[2] > b[2]:
                a, b = b, a
            if a[2] >= 0.0:
                continue  # wholly above the still-water level
            # clip at z = 0
            if b[2] > 0.0:
                b = a + (b - a) * (0.0 - a[2]) / (b[2] - a[2])
            vec = b - a
            length = float(np.linalg.norm(vec))
            n = max(1, int(np.ceil(length / strip_length)))
            s = (np.arange(n) + 0.5) / n
            pos.append(a + np.outer(s, vec))
            ax.append(np.tile(vec / length, (n, 1)))
            coef.append(np.full(n, 0.5 * water_density * m.drag_coefficient * m.diameter * length / n))
            idx.append(np.full(n, m_i))
        if not pos:
            return DragStrips.empty()
        return DragStrips(np.vstack(pos), np.vstack(ax), np.concatenate(coef),
                          np.concatenate(idx).astype(np.int64))


@njit
def morison_drag_force(q, v, rot, position, axis, coefficient, wave_velocity, out):
    """Add the strip drag and its moment about the reference point to ``out`` (6,).

    ``wave_velocity`` (n_strips, 3) holds the particle velocity at each strip for the
    current time; angular velocity is taken as the rotation rates (small angles).
    """
    wx, wy, wz = v[3], v[4], v[5]
    for s in range(coefficient.size):
        # strip position relative to the reference point, and axis, in the inertial frame
        rx = rot[0, 0] * position[s, 0] + rot[0, 1] * position[s, 1] + rot[0, 2] * position[s, 2]
        ry = rot[1, 0] * position[s, 0] + rot[1, 1] * position[s, 1] + rot[1, 2] * position[s, 2]
        rz = rot[2, 0] * position[s, 0] + rot[2, 1] * position[s, 1] + rot[2, 2] * position[s, 2]
        ax = rot[0, 0] * axis[s, 0] + rot[0, 1] * axis[s, 1] + rot[0, 2] * axis[s, 2]
        ay = rot[1, 0] * axis[s, 0] + rot[1, 1] * axis[s, 1] + rot[1, 2] * axis[s, 2]
        az = rot[2, 0] * axis[s, 0] + rot[2, 1] * axis[s, 1] + rot[2, 2] * axis[s, 2]
        # structure velocity v + omega x r
        ux = wave_velocity[s, 0] - (v[0] + wy * rz - wz * ry)
        uy = wave_velocity[s, 1] - (v[1] + wz * rx - wx * rz)
        uz = wave_velocity[s, 2] - (v[2] + wx * ry - wy * rx)
        along = ux * ax + uy * ay + uz * az
        nx = ux - along * ax
        ny = uy - along * ay
        nz = uz - along * az
        speed = (nx * nx + ny * ny + nz * nz) ** 0.5
        c = coefficient[s] * speed
        fx, fy, fz = c * nx, c * ny, c * nz
        out[0] += fx
        out[1] += fy
        out[2] += fz
        out[3] += ry * fz - rz * fy
        out[4] += rz * fx - rx * fz
        out[5] += rx * fy - ry * fx
