"""Morison drag on the submerged members, in strips (Eq. 2, F_drag).

Each strip of length L and diameter D carries f = 1/2 rho Cd D L |u_n| u_n, where u_n
is the part of the relative velocity (wave particle velocity minus the strip's
velocity) normal to the member axis. A rectangular strip (sides a, b along its section
axes e_a, e_b) takes the two normal components apart, as HydroDyn does:
f = 1/2 rho Cd L (b |u_a| u_a e_a + a |u_b| u_b e_b). Strips are the parts of the members below the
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
    """Strip centres (n, 3), unit axes (n, 3) and section axes e_a, e_b (n, 3) in the
    body frame; coefficients [kg/m] (n, 3): 1/2 rho Cd D L for round strips, and
    1/2 rho Cd b L, 1/2 rho Cd a L for the e_a and e_b components of rectangular ones."""

    position: np.ndarray
    axis: np.ndarray
    section_a: np.ndarray
    section_b: np.ndarray
    coefficient: np.ndarray
    member_index: np.ndarray

    @property
    def n_strips(self) -> int:
        return int(self.coefficient.shape[0])

    @staticmethod
    def empty() -> DragStrips:
        z = np.zeros((0, 3))
        return DragStrips(z, z, z, z, z, np.zeros(0, np.int64))

    @staticmethod
    def from_members(members: tuple[Member, ...], water_density: float,
                     strip_length: float = 2.0) -> DragStrips:
        pos, ax, ea, eb, coef, idx = [], [], [], [], [], []
        for m_i, m in enumerate(members):
            a, b = np.asarray(m.end_a, float), np.asarray(m.end_b, float)
            if a[2] > b[2]:
                a, b = b, a
            if a[2] >= 0.0:
                continue  # wholly above the still-water level
            if b[2] > 0.0:  # clip at z = 0
                b = a + (b - a) * (0.0 - a[2]) / (b[2] - a[2])
            vec = b - a
            length = float(np.linalg.norm(vec))
            n = max(1, int(np.ceil(length / strip_length)))
            s = (np.arange(n) + 0.5) / n
            u, e_a, e_b = m.section_axes()
            half = 0.5 * water_density * m.drag_coefficient * length / n
            if m.shape == "rectangular":
                c = [0.0, half * m.side_b, half * m.side_a]
            else:
                c = [half * m.diameter, 0.0, 0.0]
            pos.append(a + np.outer(s, vec))
            for store, vec3 in ((ax, u), (ea, e_a), (eb, e_b)):
                store.append(np.tile(vec3, (n, 1)))
            coef.append(np.tile(c, (n, 1)))
            idx.append(np.full(n, m_i))
        if not pos:
            return DragStrips.empty()
        return DragStrips(np.vstack(pos), np.vstack(ax), np.vstack(ea), np.vstack(eb), np.vstack(coef),
                          np.concatenate(idx).astype(np.int64))


@njit
def _rotate(rot, v, k):
    return (rot[0, 0] * v[k, 0] + rot[0, 1] * v[k, 1] + rot[0, 2] * v[k, 2],
            rot[1, 0] * v[k, 0] + rot[1, 1] * v[k, 1] + rot[1, 2] * v[k, 2],
            rot[2, 0] * v[k, 0] + rot[2, 1] * v[k, 1] + rot[2, 2] * v[k, 2])


@njit
def morison_strip_forces(q, v, rot, position, axis, section_a, section_b, coefficient, wave_velocity, strips):
    """Each strip's drag and the strip's centre, ``strips[s] = (rx, ry, rz, fx, fy, fz)``
    (n_strips, 6), for :func:`fowtsim._numerics.wrench.add_forces` to add to a load (6,).

    ``wave_velocity`` (n_strips, 3) holds the particle velocity at each strip for the
    current time; angular velocity is taken as the rotation rates (small angles).
    """
    for s in range(coefficient.shape[0]):
        strips[s, 0], strips[s, 1], strips[s, 2], strips[s, 3], strips[s, 4], strips[s, 5] = _strip_force(
            s, v, rot, position, axis, section_a, section_b, coefficient, wave_velocity)


@njit(inline="always")
def _strip_force(s, v, rot, position, axis, section_a, section_b, coefficient, wave_velocity):
    """Strip s's centre and drag (rx, ry, rz, fx, fy, fz) in the inertial axes."""
    wx, wy, wz = v[3], v[4], v[5]
    rx, ry, rz = _rotate(rot, position, s)
    ax, ay, az = _rotate(rot, axis, s)
    # relative velocity: wave minus structure (v + omega x r)
    ux = wave_velocity[s, 0] - (v[0] + wy * rz - wz * ry)
    uy = wave_velocity[s, 1] - (v[1] + wz * rx - wx * rz)
    uz = wave_velocity[s, 2] - (v[2] + wx * ry - wy * rx)
    along = ux * ax + uy * ay + uz * az
    nx = ux - along * ax
    ny = uy - along * ay
    nz = uz - along * az
    c = coefficient[s, 0] * (nx * nx + ny * ny + nz * nz) ** 0.5
    fx, fy, fz = c * nx, c * ny, c * nz
    if coefficient[s, 1] != 0.0 or coefficient[s, 2] != 0.0:
        e1x, e1y, e1z = _rotate(rot, section_a, s)
        e2x, e2y, e2z = _rotate(rot, section_b, s)
        ua = nx * e1x + ny * e1y + nz * e1z
        ub = nx * e2x + ny * e2y + nz * e2z
        ca = coefficient[s, 1] * abs(ua) * ua
        cb = coefficient[s, 2] * abs(ub) * ub
        fx += ca * e1x + cb * e2x
        fy += ca * e1y + cb * e2y
        fz += ca * e1z + cb * e2z
    return rx, ry, rz, fx, fy, fz
