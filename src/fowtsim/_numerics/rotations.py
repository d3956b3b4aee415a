"""Frame rotations for the platform pose."""

from __future__ import annotations

import math

import numpy as np

from fowtsim._numerics.jit import njit


@njit
def rotation_xyz(roll: float, pitch: float, yaw: float, out: np.ndarray) -> None:
    """Body-to-inertial rotation R = Rz(yaw) Ry(pitch) Rx(roll) into ``out`` (3, 3).

    Positive pitch turns +x towards -z (the tower top moves downwind), as in OpenFAST.
    """
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    out[0, 0] = cy * cp
    out[0, 1] = cy * sp * sr - sy * cr
    out[0, 2] = cy * sp * cr + sy * sr
    out[1, 0] = sy * cp
    out[1, 1] = sy * sp * sr + cy * cr
    out[1, 2] = sy * sp * cr - cy * sr
    out[2, 0] = -sp
    out[2, 1] = cp * sr
    out[2, 2] = cp * cr
