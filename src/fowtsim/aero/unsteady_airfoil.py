"""Unsteady airfoil aerodynamics: the 4-state Hansen-Gaunaa-Madsen model (AeroDyn's
``UA_Mod`` 4) on the quasi-steady or dynamic-inflow sector solution. The paper's rotor
uses the static polars (Section 2.2); this is an option beyond it.

Why: a blade section's lift does not follow its angle of attack at once. The shed
vorticity delays the circulatory lift (Wagner), the boundary layer delays the pressure
distribution and the separation point moves with its own lag. On the floating IEA 15 MW
these lags delay the rotor's answer to the platform's motion: OpenFAST with unsteady
airfoil aerodynamics and the tower (case A1 of ``../shared/validation/openfast``) lags its
quasi-steady twin (A2) at the wave frequency by 13 deg in rotor speed and 20 deg in blade
pitch (docs/validation.md).

Model (AeroDyn theory manual, Unsteady Aerodynamics, UAMod 4; Hansen, Gaunaa and Madsen
2004, Risø-R-1354). With T_u = c / (2 U) (U the sector's relative speed, kept in
[0.001, 50] s as AeroDyn does), omega the section's pitching rate (nose up positive:
minus the rate of the blade pitch) and alpha_34 = alpha + omega T_u the angle of attack at
the three-quarter chord, four states follow

    T_u / b1 dx1/dt + x1 = A1 alpha_34,     T_u / b2 dx2/dt + x2 = A2 alpha_34
    alpha_E = (1 - A1 - A2) alpha_34 + x1 + x2                     (effective angle)
    T_p dx3/dt + x3 = C_l^p = C_l,alpha (alpha_E - alpha_0) + pi T_u omega
    T_f dx4/dt + x4 = f_st(alpha_F),  alpha_F = x3 / C_l,alpha + alpha_0,  x4 in [0, 1]

with T_p = T_p0 T_u, T_f = T_f0 T_u, and f_st the separation point of a Kirchhoff flat
plate that reproduces the static lift: f_st = min((2 sqrt(C_l / (C_l,alpha (alpha -
alpha_0))) - 1)^2, 1) near alpha_0, 0 from where it first reaches 0 on either side. The
loads use

    C_l = C_l^st(alpha_E) + (x4 - f_st(alpha_E)) (C_l,inv - C_l,fs)(alpha_E) + pi T_u omega
    C_d = C_d^st(alpha_E) + (alpha - alpha_E) C_l + (C_d^st(alpha_E) - C_d0) dC_d''
    dC_d'' = (sqrt(f_st(alpha_E)) - sqrt(x4)) / 2 - (f_st(alpha_E) - x4) / 4

(C_l,inv = C_l,alpha (alpha - alpha_0), C_l,fs the fully separated lift (C_l^st - C_l,inv
f_st) / (1 - f_st), or C_l^st / 2 where f_st = 1). The lift is AeroDyn's x4 C_l,inv +
(1 - x4) C_l,fs written about the static polar: the two are the same wherever f_st < 1,
and this form returns the static lift exactly in steady flow also where the polar lies
above its linear part (f_st clipped at 1), where AeroDyn's gives C_l,inv instead. Below
``UACutout`` - 5 deg of angle of attack the unsteady coefficients are used, above the
cut-out the static ones, blended by a cosine in between (AeroDyn's blend); stations whose
polar has no lift slope (the cylinders at the root: C_l,alpha < 1 /rad) keep the static
polars, as AeroDyn turns UA off for them. The time constants take the defaults of
AeroDyn's airfoil file (A1 0.3, A2 0.7, b1 0.14, b2 0.53, T_f0 3, T_p0 1.7: what the
IEA-15 deck's airfoils use); HAWC2's Jones constants (0.165, 0.335, 0.0455, 0.3) are a
parameter away.

As in AeroDyn, the induction is solved with the static polars and the unsteady
coefficients give the loads (the BEMT does not see them).

Where the states live. The disk's sectors are fixed in space, but the states belong to
a blade section and travel with it: a section at azimuth psi now was at psi - Omega h a
step ago. So each sector's step starts from the state (and input) of the section that
was there, taken linearly in azimuth between the two sectors around psi - Omega h: the
transport dx/dt + Omega dx/dpsi = (source) on the N_theta sectors, upwind and
semi-Lagrangian. (Interpolation damps a once-per-revolution variation of the state by
about 6 % over one second on 36 sectors; the states themselves forget in 0.04-1.4 s.)

Integration over a step h: each filter is exact for an input linear in time between its
values at the step's two ends, with T_u frozen at its value at the step's start (the
mean over the station's sectors of their relative speed: around the annulus it varies by
a few per cent, which moves the time constants, not the steady answer); the filters are
taken in the order of the cascade (x1, x2, then x3 with alpha_E known at both ends, then
x4). h / T -> infinity gives the quasi-steady solution exactly, so no step is too long.
The state starts at the steady solution (x1 = A1 alpha, x2 = A2 alpha, x3 = C_l,inv,
x4 = f_st(alpha)), and, as the dynamic inflow's, is kept for two times: a rotor
evaluated again at the same time recomputes the same step.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from fowtsim._numerics import njit
from fowtsim._numerics.tables import uniform_lookup, uniform_lookup_pair
from fowtsim.aero import bemt
# the dynamic inflow's two-slot clock; its carried value (tau1 there) is the collective pitch here
from fowtsim.aero.dynamic_inflow import _K_READY, advance_clock
from fowtsim.aero.dynamic_inflow import _K_TAU_COMMITTED as _K_PITCH_COMMITTED
from fowtsim.aero.dynamic_inflow import _K_TAU_NOW as _K_PITCH_NOW
from fowtsim.errors import ModelError
from fowtsim.model.choices import UNSTEADY_AERO_MODELS

MODE_STEADY, MODE_HGM = 0, 1
MIN_LIFT_SLOPE = 1.0    # 1/rad: below it a station's polar has no attached flow to model (a cylinder)
ALPHA0_SEARCH_DEG = 20.0  # the zero-lift angle is sought within +-20 deg
SLOPE_FIT_DEG = 4.0     # C_l,alpha: least squares over alpha_0 +- 4 deg
CUTOUT_BLEND_DEG = 5.0  # AeroDyn blends to the static polar over 5 deg below UACutout
TU_MIN, TU_MAX = 0.001, 50.0

# state entries per sector and slot
X1, X2, X3, X4, IN_ALPHA34, IN_CLP, IN_FSTF = range(7)
N_UA = 7


@dataclass(frozen=True)
class UnsteadyAirfoil:
    """The blade sections' unsteady aerodynamics.

    Parameters
    ----------
    model : ``"none"`` (static polars, the paper) or ``"hgm"`` (Hansen-Gaunaa-Madsen,
        AeroDyn's UA_Mod 4).
    a1, a2, b1, b2 : Wagner constants of the circulatory lift [-] (AeroDyn's airfoil-file
        defaults 0.3, 0.7, 0.14, 0.53).
    tf0, tp0 : separation and pressure time constants in half-chord times T_u [-] (3, 1.7).
    cutout_deg : angle of attack above which the static polars are used [deg] (45).
    """

    model: str = "none"
    a1: float = 0.3
    a2: float = 0.7
    b1: float = 0.14
    b2: float = 0.53
    tf0: float = 3.0
    tp0: float = 1.7
    cutout_deg: float = 45.0

    def __post_init__(self) -> None:
        if self.model not in UNSTEADY_AERO_MODELS:
            raise ModelError(f"unsteady aero model must be one of {UNSTEADY_AERO_MODELS}, got {self.model!r}")
        for name in ("a1", "a2", "tf0", "tp0"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value >= 0.0):
                raise ModelError(f"unsteady aero {name} must be a number >= 0, got {value!r}")
        for name in ("b1", "b2"):
            value = getattr(self, name)
            if not (math.isfinite(value) and value > 0.0):
                raise ModelError(f"unsteady aero {name} must be a number > 0, got {value!r}")
        if self.a1 + self.a2 > 1.0:
            raise ModelError(f"unsteady aero a1 + a2 must be <= 1, got {self.a1} + {self.a2}")
        if not (CUTOUT_BLEND_DEG < self.cutout_deg <= 180.0):
            raise ModelError(f"unsteady aero cutout_deg must be in ({CUTOUT_BLEND_DEG:g}, 180], got {self.cutout_deg}")

    @property
    def mode(self) -> int:
        return MODE_STEADY if self.model == "none" else MODE_HGM

    def state(self, polars, chord: np.ndarray, n_azimuth: int) -> "AirfoilState":
        """A fresh (not yet initialised) state for stations of ``chord`` [m] with the
        disk's ``polars`` (:class:`fowtsim.aero.polars.PolarTable`), ``n_azimuth`` sectors
        per station."""
        n_r = chord.size if self.mode != MODE_STEADY else 0
        n_t = n_azimuth if self.mode != MODE_STEADY else 0
        if self.mode == MODE_STEADY:
            tables = SeparationTables(np.zeros((0, 1)), np.zeros((0, 1)), np.zeros(0), np.zeros(0), np.zeros(0),
                                      np.zeros(0, dtype=np.bool_))
        else:
            tables = separation_tables(polars)
        clock = np.zeros(6)
        return AirfoilState(self.mode, float(self.a1), float(self.a2), float(self.b1), float(self.b2),
                            float(self.tf0), float(self.tp0), math.radians(self.cutout_deg),
                            np.asarray(chord, float), *tables, np.zeros((2, n_r, n_t, N_UA)), np.zeros((2, n_r)),
                            np.zeros((n_r, n_t, bemt.N_OUT)), clock)


class SeparationTables(NamedTuple):
    f_st: np.ndarray        # (N_r, n_alpha) steady separation point on the polars' grid [-]
    lift_split: np.ndarray  # (N_r, n_alpha) C_l,inv - C_l,fs [-]
    lift_slope: np.ndarray  # (N_r,) C_l,alpha [1/rad]
    alpha_zero: np.ndarray  # (N_r,) zero-lift angle [rad]
    cd_zero: np.ndarray     # (N_r,) drag at zero lift [-]
    active: np.ndarray      # (N_r,) the station's polar has attached flow (else: static polars)


def separation_tables(polars) -> SeparationTables:
    """The separation function and the attached-separated lift difference of each
    station's polar on its angle grid (AeroDyn's construction, docstring of the module)."""
    alpha = polars.alpha
    n_r, n_a = polars.cl.shape
    f_st = np.zeros((n_r, n_a))
    split = np.zeros((n_r, n_a))
    slope = np.zeros(n_r)
    zero = np.zeros(n_r)
    cd0 = np.zeros(n_r)
    active = np.zeros(n_r, dtype=np.bool_)
    for i in range(n_r):
        cl, cd = polars.cl[i], polars.cd[i]
        a0 = _zero_lift_angle(alpha, cl)
        if a0 is None:
            continue
        near = np.abs(alpha - a0) <= math.radians(SLOPE_FIT_DEG)
        d = alpha[near] - a0
        s = float(np.dot(d, cl[near]) / np.dot(d, d))
        if s < MIN_LIFT_SLOPE:
            continue
        active[i], slope[i], zero[i] = True, s, a0
        cd0[i] = float(np.interp(a0, alpha, cd))
        f_st[i] = _separation_point(alpha, cl, a0, s)
        inviscid = s * (alpha - a0)
        attached = f_st[i] >= 1.0
        fs = np.where(attached, 0.5 * cl, (cl - inviscid * f_st[i]) / np.where(attached, 1.0, 1.0 - f_st[i]))
        split[i] = inviscid - fs
    return SeparationTables(f_st, split, slope, zero, cd0, active)


def _zero_lift_angle(alpha: np.ndarray, cl: np.ndarray) -> float | None:
    """The zero crossing of the lift with a rising slope nearest to 0 within the search
    range (None: the polar has none, a cylinder)."""
    lim = math.radians(ALPHA0_SEARCH_DEG)
    best = None
    for k in range(alpha.size - 1):
        if abs(alpha[k]) > lim or abs(alpha[k + 1]) > lim:
            continue
        if cl[k] <= 0.0 < cl[k + 1] or (cl[k] < 0.0 <= cl[k + 1]):
            a = alpha[k] - cl[k] * (alpha[k + 1] - alpha[k]) / (cl[k + 1] - cl[k])
            if best is None or abs(a) < abs(best):
                best = float(a)
    return best


def _separation_point(alpha: np.ndarray, cl: np.ndarray, a0: float, slope: float) -> np.ndarray:
    """f_st over the grid: the Kirchhoff formula from alpha_0 outwards on each side, and 0
    from the first angle where it reaches 0."""
    f = np.zeros(alpha.size)
    k0 = int(np.searchsorted(alpha, a0))
    for direction, start in ((1, k0), (-1, k0 - 1)):
        k = start
        while 0 <= k < alpha.size:
            d = alpha[k] - a0
            if abs(d) < 1e-9:
                f[k] = 1.0
            else:
                ratio = cl[k] / (slope * d)
                if ratio <= 0.25:
                    break  # f reached 0: separated from here outwards
                f[k] = min((2.0 * math.sqrt(ratio) - 1.0) ** 2, 1.0)
            k += direction
    return f


class AirfoilState(NamedTuple):
    """What the model reads and keeps (:meth:`UnsteadyAirfoil.state`)."""

    mode: int               # MODE_STEADY or MODE_HGM
    a1: float
    a2: float
    b1: float
    b2: float
    tf0: float
    tp0: float
    cutout: float           # [rad]
    chord: np.ndarray       # (N_r,) [m]
    f_st: np.ndarray        # (N_r, n_alpha) on the polars' grid
    lift_split: np.ndarray  # (N_r, n_alpha) C_l,inv - C_l,fs
    lift_slope: np.ndarray  # (N_r,) [1/rad]
    alpha_zero: np.ndarray  # (N_r,) [rad]
    cd_zero: np.ndarray     # (N_r,)
    active: np.ndarray      # (N_r,) bool
    x: np.ndarray           # (2, N_r, N_theta, N_UA) states and the filters' inputs by slot
    speed: np.ndarray       # (2, N_r) mean relative speed of the station's sectors by slot [m/s]
    sectors: np.ndarray     # (N_r, N_theta, N_OUT) phi, alpha, W, Cn, Ct with the unsteady coefficients
    clock: np.ndarray       # (6,) ready, committed slot, t committed, t now, pitch committed, pitch now


@njit(inline="always")
def _lag_coefficients(h, tau):
    """(e, q) of a first-order lag's exact step for an input linear over the step:
    y1 = e y0 + (q - e) u0 + (1 - q) u1 (tau -> 0: y1 = u1)."""
    if h <= 0.0:
        return 1.0, 1.0  # no time: the state as it was
    if tau <= 0.0:
        return 0.0, 0.0
    r = h / tau
    e = math.exp(-r)
    return e, -math.expm1(-r) / r


@njit
def lag_step(y0, u0, u1, h, tau):
    """A first-order lag tau dy/dt + y = u over a step h, u going linearly from u0 to u1
    (the exact solution)."""
    e, q = _lag_coefficients(h, tau)
    return e * y0 + (q - e) * u0 + (1.0 - q) * u1


@njit
def begin_airfoil_step(t, state, restart, pitch):
    """Start the evaluation at time t with the collective pitch now: (slot of the step's
    start, slot to write, h, pitch at the step's start); h < 0: the states start at the
    steady solution."""
    old, new, h, pitch_old = advance_clock(t, state.clock, restart)
    state.clock[_K_PITCH_NOW] = pitch
    if h < 0.0:
        state.clock[_K_PITCH_COMMITTED] = pitch
        pitch_old = pitch
    return old, new, h, pitch_old


@njit
def end_airfoil_step(state):
    state.clock[_K_READY] = 1.0


@njit(inline="always")
def _upstream(x, j0, j1, w, k):
    return (1.0 - w) * x[j0, k] + w * x[j1, k]


@njit
def airfoil_station(i, src, state, old, new, h, omega, pitch_rate, polars):
    """Station i's sectors from the step's start (slot ``old``) to now (slot ``new``):
    ``src`` (N_theta, N_OUT) the sector solutions now (quasi-steady or at the filtered
    induction: phi, alpha, W, sin and cos of phi), ``omega`` the rotor speed [rad/s]
    (the states travel with the blades), ``pitch_rate`` the collective pitch's rate
    [rad/s], ``polars`` the station's :class:`fowtsim.aero.polars.StationPolars`.
    Writes ``state.sectors[i]`` (phi, alpha, W, Cn, Ct)."""
    out = state.sectors[i]
    n_t = src.shape[0]
    if not state.active[i]:
        for j in range(n_t):
            for k in (bemt.OUT_PHI, bemt.OUT_ALPHA, bemt.OUT_W, bemt.OUT_CN, bemt.OUT_CT):
                out[j, k] = src[j, k]
        return
    x_old, x_new = state.x[old, i], state.x[new, i]  # (N_theta, N_UA) each: the station's states by slot
    row, a0_grid, inv_da = polars.row, polars.alpha0, polars.inv_dalpha
    slope, a_zero = state.lift_slope[i], state.alpha_zero[i]
    speed = 0.0
    for j in range(n_t):
        speed += src[j, bemt.OUT_W]
    speed /= n_t
    state.speed[new, i] = speed
    start = h < 0.0
    tu = 0.5 * state.chord[i] / max(state.speed[new if start else old, i], 1e-12)
    tu = min(max(tu, TU_MIN), TU_MAX)
    # the section's pitching rate, nose up: against the blade pitch's
    rate = -pitch_rate
    e1, q1 = _lag_coefficients(h, tu / state.b1)
    e2, q2 = _lag_coefficients(h, tu / state.b2)
    ep, qp = _lag_coefficients(h, state.tp0 * tu)
    ef, qf = _lag_coefficients(h, state.tf0 * tu)
    a1, a2 = state.a1, state.a2
    # the section now at sector j was at psi_j - omega h at the step's start
    shift = omega * h * n_t / (2.0 * math.pi) if h > 0.0 else 0.0
    k_shift = math.floor(shift)
    w = shift - k_shift
    cut_lo = state.cutout - math.radians(CUTOUT_BLEND_DEG)
    j0, j1 = 0, 0
    for j in range(n_t):
        alpha = src[j, bemt.OUT_ALPHA]
        alpha34 = alpha + rate * tu
        if start:
            x1, x2 = a1 * alpha34, a2 * alpha34
        else:
            j0 = (j - int(k_shift)) % n_t
            j1 = (j0 - 1) % n_t
            u0 = _upstream(x_old, j0, j1, w, IN_ALPHA34)
            x1 = e1 * _upstream(x_old, j0, j1, w, X1) + (q1 - e1) * a1 * u0 + (1.0 - q1) * a1 * alpha34
            x2 = e2 * _upstream(x_old, j0, j1, w, X2) + (q2 - e2) * a2 * u0 + (1.0 - q2) * a2 * alpha34
        alpha_e = (1.0 - a1 - a2) * alpha34 + x1 + x2
        clp = slope * (alpha_e - a_zero) + math.pi * tu * rate
        if start:
            x3 = clp
        else:
            x3 = (ep * _upstream(x_old, j0, j1, w, X3) + (qp - ep) * _upstream(x_old, j0, j1, w, IN_CLP)
                  + (1.0 - qp) * clp)
        fst_f = uniform_lookup(state.f_st, row, a0_grid, inv_da, x3 / slope + a_zero)
        if start:
            x4 = fst_f
        else:
            x4 = (ef * _upstream(x_old, j0, j1, w, X4) + (qf - ef) * _upstream(x_old, j0, j1, w, IN_FSTF)
                  + (1.0 - qf) * fst_f)
            x4 = min(max(x4, 0.0), 1.0)
        x_new[j, X1], x_new[j, X2], x_new[j, X3], x_new[j, X4] = x1, x2, x3, x4
        x_new[j, IN_ALPHA34], x_new[j, IN_CLP], x_new[j, IN_FSTF] = alpha34, clp, fst_f
        if start:
            for k in range(N_UA):
                x_old[j, k] = x_new[j, k]
        # the coefficients at the effective angle
        cl_st, cd_st = uniform_lookup_pair(polars.cl, polars.cd, row, a0_grid, inv_da, alpha_e)
        fst_e = uniform_lookup(state.f_st, row, a0_grid, inv_da, alpha_e)
        split = uniform_lookup(state.lift_split, row, a0_grid, inv_da, alpha_e)
        cl = cl_st + (x4 - fst_e) * split + math.pi * tu * rate
        dcd = 0.5 * (math.sqrt(fst_e) - math.sqrt(x4)) - 0.25 * (fst_e - x4)
        cd = cd_st + (alpha - alpha_e) * cl + (cd_st - state.cd_zero[i]) * dcd
        a_abs = abs(alpha)
        if a_abs > cut_lo:
            # towards the cut-out: the static polar (AeroDyn's cosine blend)
            cl_s, cd_s = uniform_lookup_pair(polars.cl, polars.cd, row, a0_grid, inv_da, alpha)
            if a_abs >= state.cutout:
                b = 0.0
            else:
                b = 0.5 * (1.0 + math.cos(math.pi * (a_abs - cut_lo) / (state.cutout - cut_lo)))
            cl = b * cl + (1.0 - b) * cl_s
            cd = b * cd + (1.0 - b) * cd_s
        sphi, cphi = src[j, bemt.OUT_SIN], src[j, bemt.OUT_COS]
        out[j, bemt.OUT_PHI] = src[j, bemt.OUT_PHI]
        out[j, bemt.OUT_ALPHA] = alpha
        out[j, bemt.OUT_W] = src[j, bemt.OUT_W]
        out[j, bemt.OUT_CN] = cl * cphi + cd * sphi
        out[j, bemt.OUT_CT] = cl * sphi - cd * cphi
    if start:
        state.speed[old, i] = speed
