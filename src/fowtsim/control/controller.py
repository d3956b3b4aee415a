"""The paper's controller family (Section 2.3, Fig. 4) as one compiled step, and the
Python interface every controller follows.

One step, every control period dt:
1. first-order low-pass filters on the wind-speed signal and the hub fore-aft velocity
   (x_hub_f); for the feedback of step 5 only, an optional first-order high-pass
   (washout) of x_hub_f, x_hub_w = x_hub_f - lowpass(x_hub_f) (off by default);
2. the operating-point speed V_op = V_f - relative * x_hub_f (``relative`` = 1: the
   paper's relative wind speed; 0: the inflow wind of the conventional controller);
3. the schedule at V_op: reference rotor speed, steady pitch and torque, the PI gains,
   k_beta and k_tau;
4. rotor-speed error e = Omega - Omega_ref; PI on pitch above rated and on torque below
   rated (Eqs. 12-20), blended by a smooth weight over +-0.5 m/s around rated wind; each
   integrator integrates its weighted error, stops while its actuator is saturated (no
   wind-up) and, once its loop is wholly inactive, leaks to zero (time constant 5 s);
5. platform-motion feedback beta_c = k_beta x_hub_w, tau_c = k_tau x_hub_w (Eqs. 21-22;
   x_hub_w = x_hub_f without the washout);
   a constant k_beta, and a scheduled one when ``P_KBETA_WEIGHTED`` is set (the linearised
   modified strategy), act with the pitch loop's region weight;
6. actuator limits: pitch range and rate, torque range and slew.

Strategies differ only in their parameters (see :mod:`fowtsim.control.strategies`).
"""

from __future__ import annotations

import math
from typing import NamedTuple

import numpy as np

from fowtsim._numerics import njit

# state slots
S_WIND, S_XDOT, S_INT_PITCH, S_INT_TORQUE, S_PITCH, S_TORQUE, S_READY, S_XDOT_SLOW = range(8)
N_STATE = 8
# parameter slots (scalars)
(P_DT, P_WIND_FILTER, P_XDOT_FILTER, P_RELATIVE, P_RATED_WIND, P_PITCH_MIN, P_PITCH_MAX,
 P_PITCH_RATE, P_TORQUE_MAX, P_TORQUE_RATE, P_KBETA_SCALE, P_KTAU_SCALE, P_KBETA_CONST,
 P_KBETA_WEIGHTED, P_XDOT_WASHOUT) = range(15)
N_PARAM = 15
SWITCH_HALF_WIDTH = 0.5  # m/s around rated wind
LEAK_TIME = 5.0          # s, decay of the inactive integrator


class ControllerArrays(NamedTuple):
    """The compiled controller's data (:meth:`fowtsim.control.strategies.PaperController.packed`)."""

    grid: np.ndarray   # (n,) operating-point wind speeds of the schedule [m/s], increasing
    table: np.ndarray  # (N_ROWS, n) the schedule's rows R_* over the grid (SI units)
    param: np.ndarray  # (N_PARAM,) the parameters P_*
    state: np.ndarray  # (N_STATE,) filters, integrators and actuator states S_*, updated


@njit(inline="always")  # rows are constants (R_*): a call compiled a version for each row
def _lookup(x, grid, table, row):
    n = grid.size
    if x <= grid[0]:
        return table[row, 0]
    if x >= grid[n - 1]:
        return table[row, n - 1]
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if grid[mid] <= x:
            lo = mid
        else:
            hi = mid
    w = (x - grid[lo]) / (grid[hi] - grid[lo])
    return (1.0 - w) * table[row, lo] + w * table[row, hi]


# rows of the packed schedule table
R_OMEGA, R_PITCH, R_TORQUE, R_PKP, R_PKI, R_TKP, R_TKI, R_KBETA, R_KTAU = range(9)
N_ROWS = 9


@njit
def controller_step(omega, wind, x_hub_dot, controller, out):
    """Advance the controller (:class:`ControllerArrays`) by one period from the rotor speed
    [rad/s], the wind signal [m/s] and the hub fore-aft velocity [m/s]; writes (pitch
    [rad], torque [N m], V_op, Omega_ref) into ``out`` (4,) and updates its state."""
    grid, table, param, state = controller
    dt = param[P_DT]
    if state[S_READY] == 0.0:
        state[S_WIND] = wind
        state[S_XDOT] = x_hub_dot
        state[S_XDOT_SLOW] = x_hub_dot
        state[S_READY] = 1.0
    # 1. filters (exact discretisation of a first-order low pass)
    a_w = 1.0 - math.exp(-dt * param[P_WIND_FILTER])
    a_x = 1.0 - math.exp(-dt * param[P_XDOT_FILTER])
    state[S_WIND] += a_w * (wind - state[S_WIND])
    state[S_XDOT] += a_x * (x_hub_dot - state[S_XDOT])
    xdot = state[S_XDOT]
    # the washout: the feedback sees the filtered hub velocity less its slow part
    x_feedback = xdot
    if param[P_XDOT_WASHOUT] > 0.0:
        state[S_XDOT_SLOW] += (1.0 - math.exp(-dt * param[P_XDOT_WASHOUT])) * (xdot - state[S_XDOT_SLOW])
        x_feedback = xdot - state[S_XDOT_SLOW]
    # 2-3. operating point and schedule
    v_op = state[S_WIND] - param[P_RELATIVE] * xdot
    omega_ref = _lookup(v_op, grid, table, R_OMEGA)
    pitch_ss = _lookup(v_op, grid, table, R_PITCH)
    torque_ss = _lookup(v_op, grid, table, R_TORQUE)
    kp_b = _lookup(v_op, grid, table, R_PKP)
    ki_b = _lookup(v_op, grid, table, R_PKI)
    kp_t = _lookup(v_op, grid, table, R_TKP)
    ki_t = _lookup(v_op, grid, table, R_TKI)
    k_beta = param[P_KBETA_SCALE] * _lookup(v_op, grid, table, R_KBETA)
    k_tau = param[P_KTAU_SCALE] * _lookup(v_op, grid, table, R_KTAU)
    # 4. PI loops with a smooth region switch
    s = (v_op - param[P_RATED_WIND]) / SWITCH_HALF_WIDTH
    s = min(max(0.5 * (s + 1.0), 0.0), 1.0)
    w_pitch = s * s * (3.0 - 2.0 * s)
    if param[P_KBETA_CONST] > 0.0:
        k_beta = param[P_KBETA_CONST] * w_pitch
    elif param[P_KBETA_WEIGHTED] > 0.0:
        k_beta *= w_pitch
    err = omega - omega_ref
    leak = dt / LEAK_TIME
    pitch_prev = state[S_PITCH]
    torque_prev = state[S_TORQUE]
    # pitch loop
    trial = pitch_ss + w_pitch * (kp_b * err + ki_b * state[S_INT_PITCH]) + k_beta * x_feedback
    saturated = (trial >= param[P_PITCH_MAX] and err > 0.0) or (trial <= param[P_PITCH_MIN] and err < 0.0)
    if not saturated:
        state[S_INT_PITCH] += w_pitch * err * dt
    if w_pitch == 0.0:
        state[S_INT_PITCH] -= leak * state[S_INT_PITCH]
    pitch = pitch_ss + w_pitch * (kp_b * err + ki_b * state[S_INT_PITCH]) + k_beta * x_feedback
    # torque loop
    w_torque = 1.0 - w_pitch
    trial = torque_ss + w_torque * (kp_t * err + ki_t * state[S_INT_TORQUE]) + k_tau * x_feedback
    saturated = (trial >= param[P_TORQUE_MAX] and err > 0.0) or (trial <= 0.0 and err < 0.0)
    if not saturated:
        state[S_INT_TORQUE] += w_torque * err * dt
    if w_torque == 0.0:
        state[S_INT_TORQUE] -= leak * state[S_INT_TORQUE]
    torque = torque_ss + w_torque * (kp_t * err + ki_t * state[S_INT_TORQUE]) + k_tau * x_feedback
    # 6. actuator limits
    pitch = min(max(pitch, param[P_PITCH_MIN]), param[P_PITCH_MAX])
    step = param[P_PITCH_RATE] * dt
    pitch = min(max(pitch, pitch_prev - step), pitch_prev + step)
    torque = min(max(torque, 0.0), param[P_TORQUE_MAX])
    step = param[P_TORQUE_RATE] * dt
    torque = min(max(torque, torque_prev - step), torque_prev + step)
    state[S_PITCH] = pitch
    state[S_TORQUE] = torque
    out[0] = pitch
    out[1] = torque
    out[2] = v_op
    out[3] = omega_ref
