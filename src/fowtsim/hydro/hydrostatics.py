"""Hydrostatic restoring, buoyancy and the weight of the whole system (Eq. 1's -m g
delta_i3 and Eq. 2's F_hs).

The WAMIT restoring matrix C holds the water-plane and buoyancy terms only (the
UMaineSemi WAMIT run puts the centre of gravity at the origin for that reason); the
weight acts at the rotated centre of mass, so its moment (and the -m g z_G pitch and
roll stiffness) follows the pose exactly, as in OpenFAST.
"""

from __future__ import annotations

import numpy as np

from fowtsim._numerics import njit


@njit
def hydrostatic_gravity_force(q, rot, stiffness, buoyancy, cob, weight, com, out):
    """Add rho g V0 (at the undisplaced centre of buoyancy) - C q and the weight at the
    rotated centre of mass to ``out`` (6,). ``rot`` is the body rotation (3, 3)."""
    for i in range(6):
        acc = 0.0
        for j in range(6):
            acc -= stiffness[i, j] * q[j]
        out[i] += acc
    out[2] += buoyancy - weight
    out[3] += buoyancy * cob[1]
    out[4] -= buoyancy * cob[0]
    gx = rot[0, 0] * com[0] + rot[0, 1] * com[1] + rot[0, 2] * com[2]
    gy = rot[1, 0] * com[0] + rot[1, 1] * com[1] + rot[1, 2] * com[2]
    # moment of (0, 0, -W) applied at (gx, gy, .) about the reference point
    out[3] -= weight * gy
    out[4] += weight * gx


@njit
def additional_matrix_force(q, v, preload, stiffness, linear_damping, quadratic_damping, out):
    """HydroDyn's AddF0 - AddCLin q - AddBLin v - AddBQuad |v| v, added to ``out``."""
    for i in range(6):
        acc = preload[i]
        for j in range(6):
            acc -= stiffness[i, j] * q[j] + linear_damping[i, j] * v[j]
            acc -= quadratic_damping[i, j] * abs(v[j]) * v[j]
        out[i] += acc


def gravity_stiffness(weight: float, center_of_mass: np.ndarray) -> np.ndarray:
    """The linearised restoring of the weight, -W z_G in roll and pitch (+ W x_G, W y_G
    couplings), for frequency-domain use."""
    c = np.zeros((6, 6))
    c[3, 3] = c[4, 4] = -weight * center_of_mass[2]
    c[3, 5] = weight * center_of_mass[0]
    c[4, 5] = weight * center_of_mass[1]
    return c

