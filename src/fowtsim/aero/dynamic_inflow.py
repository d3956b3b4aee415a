"""Dynamic inflow: Øye's two-time-constant filter on the quasi-steady induced velocities,
the model of AeroDyn's DBEMT (``DBEMT_Mod`` 1: constant tau1; 2: tau1 from the operating
point). The paper's rotor is quasi-steady (Section 2.2); this is an option beyond it.

Why: the wake of a 240 m rotor needs tens of seconds to adapt to a new loading, far
longer than a platform or wave period, so the induction lags the blade loads the
controller and the platform motion change. A quasi-steady BEMT lets the induction follow
at once and so halves the rotor's answer to platform motion (OpenFAST on the IEA 15 MW,
``../shared/validation/openfast``: rotor-speed std 0.223 rpm with DBEMT, 0.138 without).

Model (AeroDyn theory manual, DBEMT; Branlard et al. 2022, Eqs. 1, 6-7). Per sector of
the disk (the N_r x N_theta sectors are fixed in space, so the state belongs to a place
on the disk, not to a blade passing through it) the quasi-steady induced velocities
w_qs = (a V_x, a' V_y) of the BEMT pass through

    tau1 dw_int/dt + w_int = w_qs + k tau1 dw_qs/dt,   k = 0.6
    tau2 dw/dt     + w     = w_int

and w gives the inflow angle and the loads. The time constants are

    tau1 = 1.1 R / (U0 (1 - 1.3 min(a_bar, 0.5)))      (at most 100 s, as AeroDyn)
    tau2 = (0.39 - 0.26 (r/R)^2) tau1

with a_bar the mean axial induction of the sectors and U0 the mean inflow normal to the
disk (at least 0.1 m/s), both of the quasi-steady solution now, and R the largest
distance of a blade station from the shaft axis (AeroDyn's ``R_disk``).

With x = w_int - k w_qs the first filter needs no derivative of its input:

    tau1 dx/dt = (1 - k) w_qs - x,      tau2 dw/dt = x + k w_qs - w.

Integration over a step h: exact for an input linear in time between its values at the
two ends of the step and for tau1 frozen at its value at the step's start (AeroDyn's
finite-difference form, Eqs. 1.21 and 1.25 of its DBEMT theory: the same solution).
This holds for any h / tau, so tau -> 0 gives the quasi-steady solution
exactly, and the only error is the input's curvature within a step: relative
(omega h)^2 / 12, 4e-6 at the wave frequency for h = 0.025 s. The state starts at the
steady solution (w = w_qs, x = (1 - k) w_qs).

The state is kept for two times (the last committed step and the newest evaluation):
a rotor evaluated again at the same time recomputes the same step, so the loads are a
function of the state at the step's start and the inflow now, as the rest of the
rotor's loads are.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from fowtsim._numerics import njit
from fowtsim.aero import bemt
from fowtsim.errors import ModelError
from fowtsim.model.choices import INFLOW_MODELS

OYE_K = 0.6
TAU1_MAX = 100.0      # s, AeroDyn's cap on tau1
MAX_INDUCTION = 0.5   # a_bar is limited to this in tau1
MIN_NORMAL_SPEED = 0.1  # m/s, U0 is limited to this in tau1

MODE_QUASI_STEADY, MODE_TAU_CONSTANT, MODE_TAU_VARIES = 0, 1, 2
# clock entries
_K_READY, _K_SLOT, _K_T_COMMITTED, _K_T_NOW, _K_TAU_COMMITTED, _K_TAU_NOW = range(6)


@dataclass(frozen=True)
class DynamicInflow:
    """The rotor's inflow model.

    Parameters
    ----------
    model : ``"quasi-steady"`` (the paper: the induction follows the loads at once) or
        ``"dynamic"`` (Øye's filter, AeroDyn's DBEMT).
    tau1 : ``None``: tau1 from the operating point at every step (DBEMT_Mod 2); a number
        [s]: constant tau1 (DBEMT_Mod 1; 0 gives the quasi-steady solution).
    k : Øye's constant of the first filter's derivative term [-] (0.6).
    """

    model: str = "quasi-steady"
    tau1: float | None = None
    k: float = OYE_K

    def __post_init__(self) -> None:
        if self.model not in INFLOW_MODELS:
            raise ModelError(f"inflow model must be one of {INFLOW_MODELS}, got {self.model!r}")
        if self.tau1 is not None and not (math.isfinite(self.tau1) and self.tau1 >= 0.0):
            raise ModelError(f"dynamic inflow tau1 must be >= 0 s or None (from the operating point), got {self.tau1}")
        if not 0.0 <= self.k < 1.0:
            raise ModelError(f"dynamic inflow k must be in [0, 1), got {self.k}")

    @property
    def mode(self) -> int:
        if self.model == "quasi-steady":
            return MODE_QUASI_STEADY
        return MODE_TAU_VARIES if self.tau1 is None else MODE_TAU_CONSTANT

    def state(self, axis_distance: np.ndarray, n_azimuth: int) -> "InflowState":
        """A fresh (not yet initialised) filter state for stations at ``axis_distance``
        [m] from the shaft axis and ``n_azimuth`` sectors per station."""
        n_r = axis_distance.size
        r_disk = float(np.max(axis_distance))
        shape = (2, n_r, n_azimuth, 2) if self.mode != MODE_QUASI_STEADY else (2, 0, 0, 2)
        clock = np.zeros(6)
        clock[_K_TAU_NOW] = np.nan
        sectors = (n_r, n_azimuth) if self.mode != MODE_QUASI_STEADY else (0, 0)
        return InflowState(self.mode, float(self.k), float(self.tau1 or 0.0),
                           0.39 - 0.26 * (axis_distance / r_disk) ** 2, r_disk,
                           np.zeros(shape), np.zeros(shape), np.zeros(shape),
                           np.zeros(sectors + (bemt.N_OUT,)), clock)


class InflowState(NamedTuple):
    """What the filter reads and keeps (:meth:`DynamicInflow.state`)."""

    mode: int               # MODE_QUASI_STEADY, MODE_TAU_CONSTANT or MODE_TAU_VARIES
    k: float                # Øye's k [-]
    tau1_const: float       # tau1 of MODE_TAU_CONSTANT [s]
    tau2_ratio: np.ndarray  # (N_r,) tau2 / tau1 = 0.39 - 0.26 (r/R)^2
    r_disk: float           # R [m]
    x: np.ndarray           # (2, N_r, N_theta, 2) reduced first-filter state by slot, axial and tangential [m/s]
    w: np.ndarray           # (2, N_r, N_theta, 2) filtered induced velocities by slot [m/s]
    w_qs: np.ndarray        # (2, N_r, N_theta, 2) quasi-steady induced velocities by slot [m/s]
    # (N_r, N_theta, N_OUT) phi, alpha, W, Cn, Ct, sin and cos of phi at the filtered induction (the rest unset)
    sectors: np.ndarray
    clock: np.ndarray       # (6,) ready, committed slot, t committed, t now, tau1 committed, tau1 now


@njit
def inflow_tau1(state):
    """tau1 of the newest evaluation [s] (NaN for a quasi-steady rotor)."""
    return state.clock[_K_TAU_NOW]


@njit
def tau1_of(state, a_bar, u0):
    """tau1 [s] for the mean axial induction ``a_bar`` and normal inflow ``u0`` [m/s] of
    the disk's sectors (the constant one for DBEMT_Mod 1)."""
    if state.mode == MODE_TAU_CONSTANT:
        return state.tau1_const
    a = min(a_bar, MAX_INDUCTION)
    return min(1.1 * state.r_disk / ((1.0 - 1.3 * a) * max(u0, MIN_NORMAL_SPEED)), TAU1_MAX)


@njit(inline="always")
def _oye_update(x0, w0, u0, u1, inv_h, h, tau1, tau2, e1, e2, k, cw_ratio):
    """:func:`oye_step` with the step's constants given: 1 / h, e1 = exp(-h / tau1),
    e2 = exp(-h / tau2) and cw_ratio = tau1 / (tau1 - tau2) (shared by a station)."""
    g = (u1 - u0) * inv_h
    c = x0 - (1.0 - k) * (u0 - g * tau1)           # amplitude of the first filter's transient
    x1 = (1.0 - k) * (u1 - g * tau1) + c * e1
    f0 = u0 - (1.0 - k) * g * tau1                 # linear part of the second filter's input at 0
    cw = c * cw_ratio                              # its response to the first filter's transient
    w1 = f0 + g * (h - tau2) + cw * e1 + (w0 - (f0 - g * tau2) - cw) * e2
    return x1, w1


@njit
def oye_step(x0, w0, u0, u1, h, tau1, tau2, k):
    """(x, w) after a step h of the two filters from (x0, w0), the input going linearly
    from u0 to u1 and tau1 > tau2 > 0 frozen (the exact solution)."""
    return _oye_update(x0, w0, u0, u1, 1.0 / h, h, tau1, tau2, math.exp(-h / tau1), math.exp(-h / tau2), k,
                       tau1 / (tau1 - tau2))


@njit
def begin_step(t, state, restart):
    """Start the evaluation at time t: a new step commits the previous evaluation as the
    step's start. Returns (slot of the step's start, slot to write, h, tau1); h < 0
    means the filter starts (``restart`` or never started): its state is set to the
    steady solution."""
    return advance_clock(t, state.clock, restart)


@njit
def advance_clock(t, clock, restart):
    """The two-slot clock of a rotor state (the filter's here, the unsteady airfoil's):
    (slot of the step's start, slot to write, h, the carried value at the step's start)
    at time t; a time later than the newest evaluation commits it, with the carried
    value (``clock[5]``, written by the evaluation) as the step's start (``clock[4]``).
    h < 0: the state starts (``restart``, or never started)."""
    if restart or clock[_K_READY] == 0.0:
        clock[_K_READY] = 0.0
        clock[_K_SLOT] = 0.0
        clock[_K_T_COMMITTED] = t
        clock[_K_T_NOW] = t
        return 0, 1, -1.0, 0.0
    if t > clock[_K_T_NOW]:
        clock[_K_SLOT] = 1.0 - clock[_K_SLOT]
        clock[_K_T_COMMITTED] = clock[_K_T_NOW]
        clock[_K_TAU_COMMITTED] = clock[_K_TAU_NOW]
        clock[_K_T_NOW] = t
    old = int(clock[_K_SLOT])
    return old, 1 - old, t - clock[_K_T_COMMITTED], clock[_K_TAU_COMMITTED]


@njit
def filter_station(i, qs, state, old, new, h, tau1):
    """Station i's sectors from the step's start (slot ``old``) to now (slot ``new``)
    with their quasi-steady solution ``qs`` (N_theta, N_OUT) as the input now."""
    k = state.k
    x, w, w_qs = state.x, state.w, state.w_qs
    n_t = qs.shape[0]
    if h < 0.0 or (h > 0.0 and tau1 <= 0.0):
        # the steady solution: the filter's start, or no lag at all
        for j in range(n_t):
            for c in range(2):
                u1 = qs[j, bemt.OUT_U + c]
                for s in range(2):
                    w_qs[s, i, j, c] = u1
                    x[s, i, j, c] = (1.0 - k) * u1
                    w[s, i, j, c] = u1
        return
    if h == 0.0:
        # no time since the step's start: its state
        for j in range(n_t):
            for c in range(2):
                w_qs[new, i, j, c] = qs[j, bemt.OUT_U + c]
                x[new, i, j, c] = x[old, i, j, c]
                w[new, i, j, c] = w[old, i, j, c]
        return
    tau2 = state.tau2_ratio[i] * tau1
    inv_h = 1.0 / h
    e1 = math.exp(-h / tau1)
    e2 = math.exp(-h / tau2)
    r = tau1 / (tau1 - tau2)
    # the step is linear in (x0, w0, u0, u1): its coefficients, once for the station
    ax, aw = _oye_update(1.0, 0.0, 0.0, 0.0, inv_h, h, tau1, tau2, e1, e2, k, r)
    dw = _oye_update(0.0, 1.0, 0.0, 0.0, inv_h, h, tau1, tau2, e1, e2, k, r)[1]
    bx, bw = _oye_update(0.0, 0.0, 1.0, 0.0, inv_h, h, tau1, tau2, e1, e2, k, r)
    cx, cw = _oye_update(0.0, 0.0, 0.0, 1.0, inv_h, h, tau1, tau2, e1, e2, k, r)
    for j in range(n_t):
        for c in range(2):
            u1 = qs[j, bemt.OUT_U + c]
            x0, w0, u0 = x[old, i, j, c], w[old, i, j, c], w_qs[old, i, j, c]
            w_qs[new, i, j, c] = u1
            x[new, i, j, c] = ax * x0 + bx * u0 + cx * u1
            w[new, i, j, c] = aw * x0 + dw * w0 + bw * u0 + cw * u1


@njit
def end_step(state, a_bar, u0):
    """Finish the evaluation: tau1 of the quasi-steady solution now (the next step's
    start uses it); the filter is running from here on."""
    clock = state.clock
    tau = tau1_of(state, a_bar, u0)
    clock[_K_TAU_NOW] = tau
    if clock[_K_READY] == 0.0:
        clock[_K_TAU_COMMITTED] = tau
        clock[_K_READY] = 1.0
