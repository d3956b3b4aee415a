"""The elastic catenary with seabed contact (quasi-static mooring; Jonkman 2009, the
equations of FAST's and MAP's quasi-static lines).

For a line of unstretched length L, axial stiffness EA and submerged weight w per
length, with the anchor on the seabed, the fairlead tensions (H horizontal, V
vertical) solve, for a fairlead at horizontal distance X_F and height Z_F above the
anchor:

fully suspended (V >= wL):
    X_F = H/w [asinh(V/H) - asinh((V - wL)/H)] + H L / EA
    Z_F = H/w [sqrt(1 + (V/H)^2) - sqrt(1 + ((V - wL)/H)^2)] + (V L - w L^2/2) / EA
resting on the seabed over L_B = L - V/w, with friction coefficient C_B:
    X_F = L_B + H/w asinh(V/H) + H L / EA + C_B w / (2 EA) [-L_B^2 + (L_B - H/(C_B w)) max(L_B - H/(C_B w), 0)]
    Z_F = H/w [sqrt(1 + (V/H)^2) - 1] + V^2 / (2 EA w)

A line slack enough to hang vertically (X_F + Z_F <= L) has H = 0. Otherwise Newton's
method with the analytic Jacobian solves the equations, warm-started from the previous
solution (Peyrot and Goulois' starting guess otherwise). Written by hand because it
runs inside the compiled time loop (MoorPy's ``catenary`` costs 250-420 us a call).
"""

from __future__ import annotations

import math

import numpy as np

from fowtsim._numerics import njit
from fowtsim.errors import SimulationError

MAX_ITERATIONS = 100
TOLERANCE = 1e-10  # on the residual, relative to the line length


@njit
def catenary_residual(h, v, xf, zf, length, ea, w, cb, out):
    """Residual (X(H,V) - X_F, Z(H,V) - Z_F) and its Jacobian into ``out`` (6,):
    [rx, rz, dX/dH, dX/dV, dZ/dH, dZ/dV]."""
    a = v / h
    sa = math.sqrt(1.0 + a * a)
    lb = length - v / w
    if lb <= 0.0:
        b = (v - w * length) / h
        sb = math.sqrt(1.0 + b * b)
        x = h / w * (math.asinh(a) - math.asinh(b)) + h * length / ea
        z = h / w * (sa - sb) + (v * length - 0.5 * w * length * length) / ea
        dxdh = (math.asinh(a) - math.asinh(b) - a / sa + b / sb) / w + length / ea
        dxdv = (1.0 / sa - 1.0 / sb) / w
        dzdh = (1.0 / sa - 1.0 / sb) / w
        dzdv = (a / sa - b / sb) / w + length / ea
    else:
        x = lb + h / w * math.asinh(a) + h * length / ea
        dxdh = (math.asinh(a) - a / sa) / w + length / ea
        dxdv = (-1.0 + 1.0 / sa) / w
        if cb > 0.0:
            slack = lb - h / (cb * w)
            if slack > 0.0:
                x += (-2.0 * lb * h + h * h / (cb * w)) / (2.0 * ea)
                dxdh += (-lb + h / (cb * w)) / ea
                dxdv += h / (ea * w)
            else:
                x -= cb * w * lb * lb / (2.0 * ea)
                dxdv += cb * lb / ea
        z = h / w * (sa - 1.0) + v * v / (2.0 * ea * w)
        dzdh = (1.0 / sa - 1.0) / w
        dzdv = a / sa / w + v / (ea * w)
    out[0] = x - xf
    out[1] = z - zf
    out[2] = dxdh
    out[3] = dxdv
    out[4] = dzdh
    out[5] = dzdv


@njit
def catenary_initial_guess(xf, zf, length, w):
    """Peyrot and Goulois' starting point (H, V), as used by FAST and MAP."""
    if xf <= 0.0:
        lam = 1.0e6
    elif math.sqrt(xf * xf + zf * zf) >= length:
        lam = 0.2
    else:
        lam = math.sqrt(3.0 * ((length * length - zf * zf) / (xf * xf) - 1.0))
    h = max(abs(0.5 * w * xf / lam), 1e-3 * w * length)
    v = 0.5 * w * (zf / math.tanh(lam) + length)
    return h, v


@njit
def solve_catenary(xf, zf, length, ea, w, cb, h0, v0, work):
    """Fairlead tensions (H, V) [N] and the iterations used; (h0, v0) <= 0 means cold.

    Returns (H, V, iterations); iterations = -1 if Newton did not converge (the last
    iterate is returned and the caller must treat it as a failure).
    """
    if xf + zf <= length:
        # slack: the line can hang vertically from the fairlead and lie on the seabed,
        # so H = 0 and V carries the hanging part, Z_F = L_h + w L_h^2 / (2 EA)
        hanging = (math.sqrt(1.0 + 2.0 * w * zf / ea) - 1.0) * ea / w
        return 0.0, w * hanging, 0
    if h0 > 0.0:
        h, v = h0, v0
    else:
        h, v = catenary_initial_guess(xf, zf, length, w)
    tol = TOLERANCE * length
    for it in range(MAX_ITERATIONS):
        catenary_residual(h, v, xf, zf, length, ea, w, cb, work)
        rx, rz = work[0], work[1]
        if abs(rx) < tol and abs(rz) < tol:
            return h, v, it
        det = work[2] * work[5] - work[3] * work[4]
        dh = (work[5] * rx - work[3] * rz) / det
        dv = (work[2] * rz - work[4] * rx) / det
        # keep H positive: halve the step as needed
        while h - dh <= 0.0:
            dh *= 0.5
            dv *= 0.5
        h -= dh
        v -= dv
    return h, v, -1


def catenary(xf: float, zf: float, length: float, ea: float, w: float,
             seabed_friction: float = 0.0) -> tuple[float, float]:
    """Fairlead tensions (H, V) [N] of one line (Python entry point, cold start)."""
    h, v, it = solve_catenary(float(xf), float(zf), float(length), float(ea), float(w),
                              float(seabed_friction), -1.0, 0.0, np.empty(6))
    if it < 0:
        raise SimulationError(f"catenary did not converge for X_F={xf} m, Z_F={zf} m")
    return h, v
