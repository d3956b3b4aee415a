"""Compiled blade-element momentum solver for the sectors of one radial station
(paper Eqs. 3-8).

Formulation
-----------
The BEM equations of a sector are solved as one residual in the inflow angle phi
(Ning, 2014, "A simple solution method for the blade element momentum equations with
guaranteed convergence"), not by fixed-point iteration on a and a': for a bracket with
a sign change a root always exists and Brent's method finds it. Given phi,

* Eq. (4): alpha = phi - theta, theta = twist + pitch;
* Eqs. (7)-(8): Cn = Cl cos(phi) + Cd sin(phi), Ct = Cl sin(phi) - Cd cos(phi);
* Prandtl tip and hub losses F = F_tip F_hub;
* momentum: a = k / (1 + k), k = sigma' Cn / (4 F sin^2 phi), and for a > 0.4 the
  modified Glauert correction in Buhl's form (continuous in value and slope at a = 0.4);
  a' = k' / (1 - k'), k' = sigma' Ct / (4 F sin phi cos phi);
* Eq. (3) as the residual: sin(phi) / (1 - a) - Vx / Vy * cos(phi) / (1 + a') = 0,
  with Vx = V_in - V_a the axial and Vy = Omega r + V_t the tangential inflow of Eq. (3).

Zero axial inflow, zero rotation, reversed flow and the propeller-brake state take the
special branches of Ning's method, so every input gives finite loads.

Convergence. The paper converges a and a' to 1e-6. Brent brackets phi to ``PHI_TOL`` =
1e-10 rad (or the residual to 1e-12). The warm secant iteration accepts an iterate when
the step that reached it was below ``SECANT_STEP_TOL`` = 1e-6 rad (the secant method
converges superlinearly, so that point is within about 1e-9 rad of the root), or when the
step that would follow it, the secant's estimate of the iterate's distance to the root, is
below ``SECANT_ERROR_TOL`` = 1e-9 rad: the same closeness, without the evaluation the first
test would spend to confirm it. Measured along ``bench_bemt.py``'s coupled-like sequence
(600 steps, 50 x 36 sectors) against Brent's solves, with and without the second test: phi
within 6.4e-8 rad and a, a' within 1.8e-8 in both, the hub loads within 1.8e-9 and 1.3e-9
of each component's largest value, 3.14 and 3.34 residual evaluations a sector (the tests
check 1e-6 against a cold solve). An error bound of 1e-7 rad would take 2.74 evaluations
(hub loads within 2.0e-7); it is not the default, the dynamic inflow's check that its
zero-time-constant limit is the quasi-steady rotor to 1e-8 holds only to 2.2e-7 with it.
Either test accepts only an iterate whose residual is within ``_ACCEPT_RESIDUAL`` = 1e-7;
one beyond it takes another secant step. (Until 2026-12-22 it was solved cold: 4.3 sectors
a step of the coupled-like sequence, nearly all at the innermost station, where a Newton
step on the stored slope lands within the step test, 8e-7 rad, with a residual of
1.2e-7, and Brent's method then spent some twelve evaluations that one secant step
replaces; 3.107 against 3.137 evaluations a sector, the same closeness to Brent's roots.)

Warm start. The previous root, moved by the change of the inflow at frozen induction
(phi = atan2(Vx (1 - a), Vy (1 + a')) with the previous a, a'), starts a Newton step on
the residual slope stored at the previous root, followed by secant steps, all inside the
quadrant of the previous root. All sectors of a station iterate in lock-step so the
processor overlaps their independent evaluations. About three residual evaluations per
sector in a time loop; a sector that does not converge so is solved cold.

Station constants. Each station is described by ``c_tip = B (R_tip - r) / (2 r)`` and
``c_hub = B (r - R_hub) / (2 R_hub)``, the Prandtl exponents times |sin(phi)|; ``inf``
switches that loss off.
"""

from __future__ import annotations

import math

import numpy as np

from fowtsim._numerics import njit, uniform_lookup_pair
from fowtsim._numerics.division import divide_by, reciprocal_pair

PHI_TOL = 1e-10
SECANT_STEP_TOL = 1e-6
SECANT_ERROR_TOL = 1e-9
RESIDUAL_TOL = 1e-12
_ACCEPT_RESIDUAL = 1e-7
_MAX_SECANT = 8
_MAX_WARM_STEP = 0.2
_SMALL_VELOCITY = 1e-6
_EPS_PHI = 1e-6
_N_SCAN = 10
_MAX_BRENT = 100
_HALF_PI = 0.5 * math.pi
_LOSS_CUTOFF = 30.0  # exp(-30) ~ 1e-13: F = 1 to round-off beyond this exponent

# outputs of the sector solve, in this order (sin and cos of phi are kept for the warm start;
# u, v are the axial and tangential induced velocities a V_x, a' V_y, the dynamic inflow's input)
OUT_PHI, OUT_ALPHA, OUT_A, OUT_AP, OUT_W, OUT_CN, OUT_CT, OUT_F, OUT_SIN, OUT_COS, OUT_U, OUT_V = range(12)
N_OUT = 12

# columns of the per-station scratch array
# Rows of the warm iteration's scratch (N_WORK, n): one row per quantity, so that the
# divisions and the square root of the evaluations run over contiguous rows of sectors and
# the compiler vectorises them (the table look-ups stay in a scalar pass before them).
# State of the iterate: phi, residual, slope, status (0 iterating, 1 converged, -1 cold),
# sin, cos; the step and the candidate phi1, sin, cos; the candidate's evaluation (its
# momentum terms k, k' and, in Buhl's region, a); the secant slope through it, the step
# that would follow it and whether it is accepted; the sectors' V_x / V_y.
(_W_PHI, _W_RES, _W_SLOPE, _W_STATUS, _W_SIN, _W_COS, _W_STEP, _W_PHI1, _W_SIN1, _W_COS1,
 _W_ALPHA, _W_CN, _W_CT, _W_F, _W_R1, _W_A, _W_AP, _W_SLOPE1, _W_NEXT, _W_DONE, _W_K, _W_KP,
 _W_RATIO) = range(23)
N_WORK = 23
_SMALL_STEP = 0.01  # rad: below it the warm steps update sin/cos by _rotate_small
_SMALL_ROTATION = 0.06  # rad: below it the warm start rotates by _asin_small
# 1/6, 1/12, 1/20, 1/30, 1/42 each as two doubles (fowtsim._numerics.division)
(_H6, _L6), (_H12, _L12), (_H20, _L20), (_H30, _L30), (_H42, _L42) = (
    reciprocal_pair(y) for y in (6.0, 12.0, 20.0, 30.0, 42.0))


def station_loss_constants(n_blades: float, r: float, hub_radius: float, tip_radius: float,
                           tip_loss: bool = True, hub_loss: bool = True) -> tuple[float, float]:
    """(c_tip, c_hub) of a station at distance ``r`` from the apex (``inf`` = no loss)."""
    c_tip = 0.5 * n_blades * (tip_radius - r) / r if tip_loss else math.inf
    c_hub = 0.5 * n_blades * (r - hub_radius) / hub_radius if hub_loss and hub_radius > 0 else math.inf
    return c_tip, c_hub


# Prandtl's factor (2/pi) acos(exp(-f)) tabulated against s = sqrt(f), in which it is
# smooth (it grows like sqrt(f) at 0): linear interpolation on this grid is within 2e-8
# of the exact value (9e-9 measured) and replaces an exp and an acos (a third of the cost of
# a residual). The solve uses it only where f < 0.5 (the table in 1 / f below serves the rest).
_LOSS_TABLE_N = 16384
_LOSS_S_MAX = math.sqrt(_LOSS_CUTOFF)
_LOSS_INV_DS = _LOSS_TABLE_N / _LOSS_S_MAX
_LOSS_TABLE = 2.0 / np.pi * np.arccos(np.exp(-np.linspace(0.0, _LOSS_S_MAX, _LOSS_TABLE_N + 1) ** 2))


@njit(inline="always")
def _interpolate(table, k, x):
    """Linear interpolation in ``table`` between samples k and k + 1 at fractional index x."""
    w = x - k
    k0 = np.uint64(k)  # non-negative: unsigned, so no wraparound check is compiled in
    return (1.0 - w) * table[k0] + w * table[k0 + np.uint64(1)]


@njit
def prandtl_factor(f):
    """(2/pi) acos(exp(-f)) for f >= 0, from the table (1 beyond the cutoff)."""
    if f >= _LOSS_CUTOFF:
        return 1.0
    x = math.sqrt(f) * _LOSS_INV_DS
    return _interpolate(_LOSS_TABLE, min(int(x), _LOSS_TABLE_N - 1), x)


# The same factor against x = |sin(phi)| / c = 1 / f, the form the solve uses: the station's
# 1 / c is loop-invariant, so an evaluation multiplies where f = c / |sin(phi)| divided and
# indexes the table without a square root (the division and the root were on the path from
# one secant step to the next). F(x) is smooth on 0 <= x <= _LOSS_X_MAX (|F''| < 3): linear
# interpolation on this grid is within 3e-9 of the exact value. Beyond it (f < 0.5: two or
# three stations at the tip and the first at the hub) the table in sqrt(f) above serves.
_LOSS_X_N = 16384
_LOSS_X_MAX = 2.0
_LOSS_X_MIN = 1.0 / _LOSS_CUTOFF
_LOSS_X_INV_DX = _LOSS_X_N / _LOSS_X_MAX
_LOSS_X_TABLE = np.ones(_LOSS_X_N + 1)
_LOSS_X_TABLE[1:] = 2.0 / np.pi * np.arccos(np.exp(-1.0 / np.linspace(0.0, _LOSS_X_MAX, _LOSS_X_N + 1)[1:]))


@njit(inline="always")
def _station_factor(c, abs_sin_phi):
    """Prandtl's factor of one loss with constant ``c`` (0 < c < cutoff) at |sin(phi)|."""
    x = abs_sin_phi * (1.0 / c)
    if x <= _LOSS_X_MIN:
        return 1.0
    if x < _LOSS_X_MAX:
        x *= _LOSS_X_INV_DX  # exact: a power of two, so x < _LOSS_X_N
        return _interpolate(_LOSS_X_TABLE, int(x), x)
    f = c / abs_sin_phi
    return prandtl_factor(f) if f < _LOSS_CUTOFF else 1.0


@njit(inline="always")
def _loss_factor(c_tip, c_hub, abs_sin_phi):
    # |sin(phi)| <= 1, so f >= c: a station whose constant is past the cutoff has no loss
    # at any inflow angle (the outer two thirds for the hub loss)
    f_total = 1.0
    if c_tip < _LOSS_CUTOFF:
        f_total = _station_factor(c_tip, abs_sin_phi)
    if c_hub < _LOSS_CUTOFF:
        f_total *= _station_factor(c_hub, abs_sin_phi)
    return max(f_total, 1e-12)


@njit
def _evaluate(phi, vx, vy, theta, sigma_p, c_tip, c_hub, polars):
    """Residual of Eq. (3) at ``phi`` with the induction, coefficients and loss factor.

    Returns (residual, a, a', cn, ct, F, alpha, u, v); u, v are the axial and tangential
    induced velocities, the only induction defined when Vx or Vy is zero.
    """
    return _evaluate_sc(phi, math.sin(phi), math.cos(phi), vx, vy, theta, sigma_p, c_tip, c_hub, polars)


@njit(inline="always")
def _rotate_small(s0, c0, d):
    """(sin, cos) of phi + d from those of phi, for |d| <= _SMALL_STEP: Taylor series of
    sin d and cos d to machine precision (the omitted terms are below 3e-21). The series'
    divisions by 6, 20, 42, 12 and 30 are made without a divide instruction and give the
    same doubles (:func:`fowtsim._numerics.division.divide_by`; the division by 2 is a
    product already)."""
    d2 = d * d
    sd = d * (1.0 - divide_by(d2, _H6, _L6) * (1.0 - divide_by(d2, _H20, _L20) * (1.0 - divide_by(d2, _H42, _L42))))
    cd = 1.0 - d2 / 2.0 * (1.0 - divide_by(d2, _H12, _L12) * (1.0 - divide_by(d2, _H30, _L30)))
    return s0 * cd + c0 * sd, c0 * cd - s0 * sd


@njit(inline="always")
def _asin_small(x):
    """asin(x) for |x| <= _SMALL_ROTATION by its series to x**13 (the omitted terms are
    below 1.1e-19 |x|): the warm start's rotation from the previous root to the predicted
    inflow angle, which exceeds _SMALL_STEP in about half of a turbulent loop's sectors,
    without a call to atan2."""
    x2 = x * x
    return x * (1.0 + x2 * (1.0 / 6.0 + x2 * (3.0 / 40.0 + x2 * (5.0 / 112.0 + x2 * (
        35.0 / 1152.0 + x2 * (63.0 / 2816.0 + x2 * (231.0 / 13312.0)))))))


@njit(inline="always")
def section_coefficients(phi, sphi, cphi, theta, polars):
    """Angle of attack (Eq. 4, wrapped to -pi..pi) and the normal and tangential force
    coefficients (Eqs. 7-8) of a section at inflow angle phi and local pitch theta."""
    alpha = phi - theta
    if alpha > math.pi:
        alpha -= 2.0 * math.pi
    elif alpha < -math.pi:
        alpha += 2.0 * math.pi
    cl, cd = uniform_lookup_pair(polars.cl, polars.cd, polars.row, polars.alpha0, polars.inv_dalpha, alpha)
    return alpha, cl * cphi + cd * sphi, cl * sphi - cd * cphi


@njit(inline="always")
def _evaluate_sc(phi, sphi, cphi, vx, vy, theta, sigma_p, c_tip, c_hub, polars):
    """:func:`_evaluate` with sin(phi) and cos(phi) given (the warm iteration carries them)."""
    alpha, cn, ct = section_coefficients(phi, sphi, cphi, theta, polars)
    F = _loss_factor(c_tip, c_hub, abs(sphi))
    k = sigma_p * cn / (4.0 * F * sphi * sphi)
    kp = sigma_p * ct / (4.0 * F * sphi * cphi)

    if abs(vx) < _SMALL_VELOCITY:
        # no axial inflow (hover-like): only the axial induced velocity is defined
        sgn = 1.0 if phi >= 0.0 else -1.0
        u = sgn * kp * cn / ct * vy if ct != 0.0 else 0.0
        res = sphi * sphi + sgn * cn * sigma_p / (4.0 * F)
        return res, 0.0, 0.0, cn, ct, F, alpha, u, 0.0
    if abs(vy) < _SMALL_VELOCITY:
        # no rotation (parked rotor): only the tangential induced velocity is defined
        v = k * ct / cn * abs(vx) if cn != 0.0 else 0.0
        sgn = 1.0 if vx >= 0.0 else -1.0
        res = sgn * 4.0 * F * sphi * cphi - ct * sigma_p
        return res, 0.0, 0.0, cn, ct, F, alpha, 0.0, v

    if phi < 0.0:
        k = -k
    if abs(k + 1.0) < 1e-6:
        return 1.0, 0.0, 0.0, cn, ct, F, alpha, 0.0, 0.0
    if vx < 0.0:
        kp = -kp
    if abs(kp - 1.0) < 1e-6:
        return 1.0, 0.0, 0.0, cn, ct, F, alpha, 0.0, 0.0
    ap = kp / (1.0 - kp)
    if k <= 2.0 / 3.0:
        # momentum region, a <= 0.4: 1 / (1 - a) = 1 + k and 1 / (1 + a') = 1 - k'
        a = k / (1.0 + k)
        res = sphi * (1.0 + k) - vx / vy * cphi * (1.0 - kp)
    else:
        # Buhl's modified Glauert correction for a > 0.4
        g1 = 2.0 * F * k - (10.0 / 9.0 - F)
        g2 = 2.0 * F * k - F * (4.0 / 3.0 - F)
        g3 = 2.0 * F * k - (25.0 / 9.0 - 2.0 * F)
        if abs(g3) < 1e-6:
            a = 1.0 - 1.0 / (2.0 * math.sqrt(g2))
        else:
            a = (g1 - math.sqrt(g2)) / g3
        res = sphi / (1.0 - a) - vx / vy * cphi * (1.0 - kp)
    return res, a, ap, cn, ct, F, alpha, a * vx, ap * vy


@njit
def _residual(phi, vx, vy, theta, sigma_p, c_tip, c_hub, polars):
    return _evaluate(phi, vx, vy, theta, sigma_p, c_tip, c_hub, polars)[0]


@njit
def _store(out, phi, sphi, cphi, vx, vy, evaluated):
    """Write the solution at ``phi`` (``evaluated``: what :func:`_evaluate` returns there)."""
    _, a, ap, cn, ct, F, alpha, u, v = evaluated
    ux = vx - u
    uy = vy + v
    out[OUT_PHI] = phi
    out[OUT_SIN] = sphi
    out[OUT_COS] = cphi
    out[OUT_ALPHA] = alpha
    out[OUT_A] = a
    out[OUT_AP] = ap
    out[OUT_W] = math.sqrt(ux * ux + uy * uy)
    out[OUT_CN] = cn
    out[OUT_CT] = ct
    out[OUT_F] = F
    out[OUT_U] = u
    out[OUT_V] = v


@njit(inline="always")
def sector_at_induction(vx, vy, u, v, theta, polars, qs, out):
    """The sector's solution ``out`` when its induced velocities are given (u axial, v
    tangential, as the dynamic inflow sets them) instead of solved for: inflow angle
    phi = atan2(V_x - u, V_y + v) (Eq. 3 with a = u / V_x, a' = v / V_y), Eqs. (4), (7),
    (8). ``qs`` is the quasi-steady solution of the sector. Writes phi, alpha, W, Cn,
    Ct, sin and cos of phi (what the loads and the unsteady airfoil read; the induced
    velocities are the filter's)."""
    ux = vx - u
    uy = vy + v
    w = math.sqrt(ux * ux + uy * uy)
    if w > 0.0:
        inv_w = 1.0 / w
        sphi, cphi = ux * inv_w, uy * inv_w
    else:
        sphi, cphi = 0.0, 1.0
    # the filtered angle is near the quasi-steady one: a rotation of it, without atan2
    sd = sphi * qs[OUT_COS] - cphi * qs[OUT_SIN]
    cd = cphi * qs[OUT_COS] + sphi * qs[OUT_SIN]
    if cd > 0.0 and abs(sd) <= _SMALL_ROTATION:
        phi = qs[OUT_PHI] + _asin_small(sd)
    else:
        phi = math.atan2(ux, uy)
    alpha, cn, ct = section_coefficients(phi, sphi, cphi, theta, polars)
    out[OUT_PHI] = phi
    out[OUT_ALPHA] = alpha
    out[OUT_W] = w
    out[OUT_CN] = cn
    out[OUT_CT] = ct
    out[OUT_SIN] = sphi
    out[OUT_COS] = cphi


@njit
def _brent(xa, xb, fa, fb, vx, vy, theta, sigma_p, c_tip, c_hub, polars):
    """Brent's method on [xa, xb] with fa * fb <= 0. Returns (root, slope, n_evals)."""
    xc, fc = xa, fa
    d = xb - xa
    e = d
    slope = (fb - fa) / (xb - xa) if xb != xa else 0.0
    n_eval = 0
    for _ in range(_MAX_BRENT):
        if (fb > 0.0) == (fc > 0.0):
            xc, fc = xa, fa
            d = xb - xa
            e = d
        if abs(fc) < abs(fb):
            xa, xb, xc = xb, xc, xb
            fa, fb, fc = fb, fc, fb
        tol = 4.0e-16 * abs(xb) + 0.5 * PHI_TOL
        m = 0.5 * (xc - xb)
        if abs(m) <= tol or abs(fb) < RESIDUAL_TOL:
            break
        if abs(e) >= tol and abs(fa) > abs(fb):
            # inverse quadratic interpolation, or secant when only two points are known
            s = fb / fa
            if xa == xc:
                p = 2.0 * m * s
                q = 1.0 - s
            else:
                q = fa / fc
                t = fb / fc
                p = s * (2.0 * m * q * (q - t) - (xb - xa) * (t - 1.0))
                q = (q - 1.0) * (t - 1.0) * (s - 1.0)
            if p > 0.0:
                q = -q
            else:
                p = -p
            if 2.0 * p < min(3.0 * m * q - abs(tol * q), abs(e * q)):
                e = d
                d = p / q
            else:
                d = m
                e = m
        else:
            d = m
            e = m
        xa, fa = xb, fb
        if abs(d) > tol:
            xb += d
        else:
            xb += tol if m > 0.0 else -tol
        fb = _residual(xb, vx, vy, theta, sigma_p, c_tip, c_hub, polars)
        n_eval += 1
        if xb != xa:
            slope = (fb - fa) / (xb - xa)
    return xb, slope, n_eval


@njit
def _quadrant(q):
    """Bounds of the four inflow-angle quadrants searched by the cold start."""
    if q == 1:
        return _EPS_PHI, _HALF_PI
    if q == 2:
        return -_HALF_PI, -_EPS_PHI
    if q == 3:
        return _HALF_PI, math.pi - _EPS_PHI
    return -math.pi + _EPS_PHI, -_HALF_PI


@njit
def _quadrant_of(phi):
    if phi > 0.0:
        return (_EPS_PHI, _HALF_PI) if phi <= _HALF_PI else (_HALF_PI, math.pi - _EPS_PHI)
    return (-_HALF_PI, -_EPS_PHI) if phi >= -_HALF_PI else (-math.pi + _EPS_PHI, -_HALF_PI)


@njit
def _quadrant_order(vx, vy, theta):
    """Order in which to search the quadrants, most likely root first (Ning, 2021)."""
    vx0 = abs(vx) < _SMALL_VELOCITY
    vy0 = abs(vy) < _SMALL_VELOCITY
    if vx0 and vy0:
        return 0, 0, 0, 0, False
    if vx0:
        if vy > 0.0:
            return (1, 2, 0, 0, False) if theta > 0.0 else (2, 1, 0, 0, False)
        return (3, 4, 0, 0, False) if theta > 0.0 else (4, 3, 0, 0, False)
    if vy0:
        if abs(theta) < _HALF_PI:
            return (1, 3, 0, 0, True) if vx > 0.0 else (2, 4, 0, 0, True)
        return (3, 1, 0, 0, True) if vx > 0.0 else (4, 2, 0, 0, True)
    if vx > 0.0 and vy > 0.0:
        return 1, 2, 3, 4, False
    if vx < 0.0 and vy > 0.0:
        return 2, 1, 4, 3, False
    if vx > 0.0:
        return 3, 4, 1, 2, False
    return 4, 3, 2, 1, False


@njit
def solve_sector_cold(vx, vy, theta, sigma_p, c_tip, c_hub, polars, out):
    """Solve one sector from scratch: bracket search over the quadrants, then Brent.

    Writes phi, alpha, a, a', W, Cn, Ct, F into ``out`` (zeros, F = 1, when Vx = Vy = 0:
    no relative flow, no load) and returns (slope of the residual at the root, number of
    residual evaluations).
    """
    q1, q2, q3, q4, from90 = _quadrant_order(vx, vy, theta)
    n_eval = 0
    for q in (q1, q2, q3, q4):
        if q == 0:
            break
        lo, hi = _quadrant(q)
        # scan away from the +-90 deg edge for q2/q4 (towards it when Vy = 0)
        backward = (q == 1) if from90 else (q == 2 or q == 4)
        x0 = hi if backward else lo
        step = (lo - hi) / _N_SCAN if backward else (hi - lo) / _N_SCAN
        f0 = _residual(x0, vx, vy, theta, sigma_p, c_tip, c_hub, polars)
        n_eval += 1
        for _ in range(_N_SCAN):
            x1 = x0 + step
            f1 = _residual(x1, vx, vy, theta, sigma_p, c_tip, c_hub, polars)
            n_eval += 1
            if (f0 > 0.0) != (f1 > 0.0) or f1 == 0.0:
                phi, slope, nb = _brent(x0, x1, f0, f1, vx, vy, theta, sigma_p, c_tip, c_hub, polars)
                evaluated = _evaluate(phi, vx, vy, theta, sigma_p, c_tip, c_hub, polars)
                _store(out, phi, math.sin(phi), math.cos(phi), vx, vy, evaluated)
                return slope, n_eval + nb + 1
            x0, f0 = x1, f1
    for k in range(N_OUT):
        out[k] = 0.0
    out[OUT_F] = 1.0
    return 0.0, n_eval


@njit(inline="always")
def _look_up(work, j, phi, sphi, cphi, theta, c_tip, c_hub, polars):
    """Sector j's polar and loss factor at phi into the scratch (the scalar part of an
    evaluation: the table look-ups and their branches)."""
    alpha, cn, ct = section_coefficients(phi, sphi, cphi, theta, polars)
    work[_W_ALPHA, j] = alpha
    work[_W_CN, j] = cn
    work[_W_CT, j] = ct
    work[_W_F, j] = _loss_factor(c_tip, c_hub, abs(sphi))


@njit(inline="always")
def _momentum_rows(work, row_phi, row_sin, row_cos, vx, sigma_p):
    """:func:`_evaluate_sc`'s momentum balance (the axial and tangential inflow not near
    zero) for every sector at once from the looked-up coefficients: the residual into row
    R1, k and k' into rows K, KP. Branch-free, the same arithmetic as :func:`_evaluate_sc`
    term by term, so the same values; sectors not being evaluated compute values no one
    reads. Only what the next secant step needs is made here: the residual of the momentum
    region (a <= 0.4). Returns how many sectors lie beyond it, where
    :func:`_buhl_rows` gives the residual, and a; a and a' of the momentum region are made
    from k and k' for the accepted iterate only (:func:`_induction`). Eight divisions and a
    square root a sector became two: the evaluations waited on the divider."""
    phi_r, s_r, c_r = work[row_phi], work[row_sin], work[row_cos]
    cn_r, ct_r, f_r, ratio_r = work[_W_CN], work[_W_CT], work[_W_F], work[_W_RATIO]
    r_r, k_r, kp_r = work[_W_R1], work[_W_K], work[_W_KP]
    beyond = 0
    for j in range(vx.shape[0]):
        sphi, cphi, F, phi = s_r[j], c_r[j], f_r[j], phi_r[j]
        k = sigma_p * cn_r[j] / (4.0 * F * sphi * sphi)
        kp = sigma_p * ct_r[j] / (4.0 * F * sphi * cphi)
        k = -k if phi < 0.0 else k
        kp = -kp if vx[j] < 0.0 else kp
        brake = (abs(k + 1.0) < 1e-6) | (abs(kp - 1.0) < 1e-6)
        inflow = ratio_r[j] * cphi * (1.0 - kp)
        res = sphi * (1.0 + k) - inflow
        beyond += 0 if k <= 2.0 / 3.0 else 1
        r_r[j] = 1.0 if brake else res
        k_r[j] = k
        kp_r[j] = kp
    return beyond


@njit(inline="always")
def _brake(k, kp):
    return abs(k + 1.0) < 1e-6 or abs(kp - 1.0) < 1e-6


@njit(inline="always")
def _buhl_rows(work, row_sin, row_cos, status):
    """The residual and a of the evaluated sectors (status 0) beyond the momentum region
    (k > 2/3, a > 0.4: Buhl's modified Glauert correction) into rows R1 and A, after
    :func:`_momentum_rows`; :func:`_evaluate_sc`'s arithmetic."""
    s_r, c_r, f_r, ratio_r = work[row_sin], work[row_cos], work[_W_F], work[_W_RATIO]
    r_r, a_r, k_r, kp_r = work[_W_R1], work[_W_A], work[_W_K], work[_W_KP]
    for j in range(status.shape[0]):
        k, kp = k_r[j], kp_r[j]
        if status[j] != 0.0 or k <= 2.0 / 3.0 or _brake(k, kp):
            continue
        sphi, cphi, F = s_r[j], c_r[j], f_r[j]
        g1 = 2.0 * F * k - (10.0 / 9.0 - F)
        g2 = 2.0 * F * k - F * (4.0 / 3.0 - F)
        g3 = 2.0 * F * k - (25.0 / 9.0 - 2.0 * F)
        root = math.sqrt(g2)
        a = 1.0 - 1.0 / (2.0 * root) if abs(g3) < 1e-6 else (g1 - root) / g3
        inflow = ratio_r[j] * cphi * (1.0 - kp)
        r_r[j] = sphi / (1.0 - a) - inflow
        a_r[j] = a


@njit(inline="always")
def _induction(work, j):
    """(a, a') of sector j's evaluated candidate (rows K, KP, A of :func:`_momentum_rows`
    and :func:`_buhl_rows`; :func:`_evaluate_sc`'s arithmetic). Never called on a braked
    evaluation: its residual is 1, never accepted."""
    k, kp = work[_W_K, j], work[_W_KP, j]
    a = k / (1.0 + k) if k <= 2.0 / 3.0 else work[_W_A, j]
    return a, kp / (1.0 - kp)


@njit(inline="always")
def _secant_rows(work, n):
    """The secant slope through the previous iterate and the candidate, the next step
    from the candidate, and whether the candidate is accepted (row DONE, 1 or 0: the
    convergence tests of the module docstring), for every sector at once (the two
    divisions of a secant step and the tests, vectorised; the same arithmetic as one
    sector's, so the same values; the tests made in the scalar update pass cost more
    than the evaluations they saved)."""
    r_r, f_r, step_r = work[_W_R1], work[_W_RES], work[_W_STEP]
    slope_r, next_r, done_r = work[_W_SLOPE1], work[_W_NEXT], work[_W_DONE]
    for j in range(n):
        r = r_r[j]
        step = step_r[j]
        slope = (r - f_r[j]) / step
        nxt = -r / slope
        slope_r[j] = slope
        next_r[j] = nxt
        done = ((abs(step) < SECANT_STEP_TOL) | (abs(nxt) < SECANT_ERROR_TOL) | (abs(r) < RESIDUAL_TOL)) & (
            abs(r) <= _ACCEPT_RESIDUAL)
        done_r[j] = 1.0 if done else 0.0


@njit(inline="always")
def _predicted_rows(vx, vy, out, work):
    """The direction (sin, cos) of the frozen-induction inflow of every sector at once into
    rows SIN1, COS1, its norm into row STEP (the warm start's square root and divisions,
    vectorised; the previous induction is copied out of ``out`` into rows A, AP first)."""
    n = vx.shape[0]
    a_r, ap_r = work[_W_A], work[_W_AP]
    for j in range(n):
        a_r[j] = out[j, OUT_A]
        ap_r[j] = out[j, OUT_AP]
    sp_r, cp_r, norm_r = work[_W_SIN1], work[_W_COS1], work[_W_STEP]
    for j in range(n):
        ax = vx[j] * (1.0 - a_r[j])
        ay = vy[j] * (1.0 + ap_r[j])
        norm = math.sqrt(ax * ax + ay * ay)
        norm_r[j] = norm
        sp_r[j] = ax / norm
        cp_r[j] = ay / norm


@njit(inline="always")
def _candidate_rows(work, n):
    """The secant step's candidate of every sector at once: phi1 = phi + step and its sine
    and cosine by :func:`_rotate_small` (rows STEP, PHI1, SIN1, COS1; a step too large for
    the series is given the library's sine and cosine afterwards, sector by sector)."""
    step_r, next_r, phi_r, phi1_r = work[_W_STEP], work[_W_NEXT], work[_W_PHI], work[_W_PHI1]
    s_r, c_r, s1_r, c1_r = work[_W_SIN], work[_W_COS], work[_W_SIN1], work[_W_COS1]
    for j in range(n):
        step = next_r[j]
        step_r[j] = step
        phi1_r[j] = phi_r[j] + step
        s1, c1 = _rotate_small(s_r[j], c_r[j], step)
        s1_r[j] = s1
        c1_r[j] = c1


@njit(inline="always")
def _near_zero_inflow(vx, vy):
    return abs(vx) < _SMALL_VELOCITY or abs(vy) < _SMALL_VELOCITY


@njit
def solve_station(vx, vy, theta, sigma_p, c_tip, c_hub, polars, phi_state, slope_state, warm, out, work):
    """Solve all sectors of one radial station (same r, chord, theta; own inflow).

    Parameters
    ----------
    vx, vy : (n,) float
        Axial (normal to the coned rotor surface, downwind positive) and tangential
        (against the blade motion: Omega r cos(cone) in still air) inflow [m/s].
    theta : float
        Local pitch, twist + blade pitch [rad].
    sigma_p : float
        Local solidity B c / (2 pi r) [-].
    c_tip, c_hub : float
        Loss constants of the station (:func:`station_loss_constants`).
    polars : StationPolars
        The polar table and this station's row in it.
    phi_state, slope_state : (n,) float
        Previous roots and residual slopes; updated in place.
    warm : bool
        Start from ``phi_state`` and the previous ``out`` (a, a') instead of searching.
    out : (n, N_OUT) float
        Previous solution on entry (used when warm), the new one on exit.
    work : (N_WORK, n) float
        Scratch space, one row per quantity.

    Each pass of the warm iteration looks up every iterating sector's coefficients, then
    solves their momentum balances together (:func:`_momentum_rows`), then updates them:
    the iterates are those of a sector-by-sector secant iteration, value for value.

    Returns
    -------
    int : the number of residual evaluations.
    """
    n = vx.shape[0]
    n_eval = 0
    status = work[_W_STATUS]
    for j in range(n):
        status[j] = -1.0
    if warm:
        ratio = work[_W_RATIO]
        for j in range(n):
            ratio[j] = vx[j] / vy[j]
        _predicted_rows(vx, vy, out, work)
        sp_r, cp_r, norm_r = work[_W_SIN1], work[_W_COS1], work[_W_STEP]
        for j in range(n):
            phi0 = phi_state[j]
            s0 = slope_state[j]
            lo, hi = _quadrant_of(phi0)
            if not (lo <= phi0 <= hi) or s0 == 0.0 or not math.isfinite(s0):
                continue
            ax = vx[j] * (1.0 - out[j, OUT_A])
            ay = vy[j] * (1.0 + out[j, OUT_AP])
            s0_, c0_ = out[j, OUT_SIN], out[j, OUT_COS]
            if norm_r[j] > 0.0:
                sp, cp = sp_r[j], cp_r[j]
                # the predicted angle atan2(ax, ay) as the previous root plus a small
                # rotation; sin and cos of the prediction come with it, no trigonometry
                sd = sp * c0_ - cp * s0_
                cd = cp * c0_ + sp * s0_
                if cd > 0.0 and abs(sd) <= _SMALL_ROTATION:
                    pred = phi0 + _asin_small(sd)
                else:
                    pred = math.atan2(ax, ay)
                if lo < pred < hi:
                    phi0, s0_, c0_ = pred, sp, cp
            work[_W_PHI, j] = phi0
            work[_W_SIN, j] = s0_
            work[_W_COS, j] = c0_
            work[_W_SLOPE, j] = s0
            status[j] = 0.0
            _look_up(work, j, phi0, s0_, c0_, theta, c_tip, c_hub, polars)
        if _momentum_rows(work, _W_PHI, _W_SIN, _W_COS, vx, sigma_p) > 0:
            _buhl_rows(work, _W_SIN, _W_COS, status)
        special = False
        for j in range(n):
            special |= _near_zero_inflow(vx[j], vy[j])
        res_r, r1_r, slope_r, next_r = work[_W_RES], work[_W_R1], work[_W_SLOPE], work[_W_NEXT]
        for j in range(n):
            if status[j] != 0.0:
                continue
            if special and _near_zero_inflow(vx[j], vy[j]):
                r1_r[j] = _evaluate_sc(work[_W_PHI, j], work[_W_SIN, j], work[_W_COS, j], vx[j], vy[j],
                                       theta, sigma_p, c_tip, c_hub, polars)[0]
            n_eval += 1
        for j in range(n):
            res_r[j] = r1_r[j]
            next_r[j] = -r1_r[j] / slope_r[j]
        for _ in range(_MAX_SECANT):
            pending = 0
            _candidate_rows(work, n)
            for j in range(n):
                if status[j] != 0.0:
                    continue
                step = work[_W_STEP, j]
                phi1 = work[_W_PHI1, j]
                lo, hi = _quadrant_of(work[_W_PHI, j])
                if abs(step) > _MAX_WARM_STEP or phi1 <= lo or phi1 >= hi:
                    status[j] = -1.0
                    continue
                if abs(step) > _SMALL_STEP:
                    work[_W_SIN1, j] = math.sin(phi1)
                    work[_W_COS1, j] = math.cos(phi1)
                pending += 1
                _look_up(work, j, phi1, work[_W_SIN1, j], work[_W_COS1, j], theta, c_tip, c_hub, polars)
            if pending == 0:
                break
            if _momentum_rows(work, _W_PHI1, _W_SIN1, _W_COS1, vx, sigma_p) > 0:
                _buhl_rows(work, _W_SIN1, _W_COS1, status)
            if special:
                for j in range(n):
                    if status[j] == 0.0 and _near_zero_inflow(vx[j], vy[j]):
                        r1_r[j] = _evaluate_sc(work[_W_PHI1, j], work[_W_SIN1, j], work[_W_COS1, j], vx[j],
                                               vy[j], theta, sigma_p, c_tip, c_hub, polars)[0]
            _secant_rows(work, n)
            pending = 0
            for j in range(n):
                if status[j] != 0.0:
                    continue
                f0 = work[_W_RES, j]
                phi1, s1, c1 = work[_W_PHI1, j], work[_W_SIN1, j], work[_W_COS1, j]
                res = r1_r[j]
                n_eval += 1
                if res == f0:
                    status[j] = -1.0
                    continue
                slope = work[_W_SLOPE1, j]
                if work[_W_DONE, j] != 0.0:  # converged (_secant_rows' tests)
                    if special and _near_zero_inflow(vx[j], vy[j]):
                        evaluated = _evaluate_sc(phi1, s1, c1, vx[j], vy[j], theta, sigma_p, c_tip, c_hub, polars)
                    else:
                        a, ap = _induction(work, j)
                        evaluated = (res, a, ap, work[_W_CN, j], work[_W_CT, j], work[_W_F, j],
                                     work[_W_ALPHA, j], a * vx[j], ap * vy[j])
                    _store(out[j], phi1, s1, c1, vx[j], vy[j], evaluated)
                    phi_state[j] = phi1
                    slope_state[j] = slope
                    status[j] = 1.0
                    continue
                work[_W_PHI, j] = phi1
                work[_W_SIN, j] = s1
                work[_W_COS, j] = c1
                work[_W_RES, j] = res
                work[_W_SLOPE, j] = slope
                pending += 1
            if pending == 0:
                break
    for j in range(n):
        if status[j] == 1.0:
            continue
        slope, ne = solve_sector_cold(vx[j], vy[j], theta, sigma_p, c_tip, c_hub, polars, out[j])
        if out[j, OUT_W] > 0.0:
            phi_state[j] = out[j, OUT_PHI]
            slope_state[j] = slope
        n_eval += ne
    return n_eval


def solve_sectors(vx, vy, theta: float, sigma_p: float, c_tip: float, c_hub: float, table,
                  row: int = 0, phi_state=None, slope_state=None, previous=None,
                  warm: bool = False) -> tuple[np.ndarray, np.ndarray, np.ndarray, int]:
    """Python entry to :func:`solve_station` for tests and exploration (not for loops).

    Returns (out (n, N_OUT), phi_state, slope_state, n_evals).
    """
    vx = np.atleast_1d(np.asarray(vx, float)).copy()
    vy = np.broadcast_to(np.asarray(vy, float), vx.shape).copy()
    n = vx.size
    phi_state = np.zeros(n) if phi_state is None else np.array(phi_state, float)
    slope_state = np.zeros(n) if slope_state is None else np.array(slope_state, float)
    out = np.zeros((n, N_OUT)) if previous is None else np.array(previous, float)
    work = np.zeros((N_WORK, n))
    n_eval = solve_station(vx, vy, float(theta), float(sigma_p), float(c_tip), float(c_hub),
                           table.station(int(row)), phi_state, slope_state, warm, out, work)
    return out, phi_state, slope_state, n_eval
