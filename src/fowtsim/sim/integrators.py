"""Fixed-step Adams-Bashforth-Moulton predictor-corrector (PECE), compiled.

Why this scheme: every force evaluation falls on the step grid t_n, so the radiation
convolution, the wave kinematics and (later) the rotor-disk wind are needed only at
grid times, and a step costs two evaluations (RK4 would need four, two of them at
half steps). The order ramps 1 -> 4 over the first steps, so no separate starter is
needed. This is the scheme OpenFAST's glue code also uses (ABM4).

The step contract, shared by every loop that uses it:
1. ``abm_predict(y, f_hist, n_hist, dt, y_pred)``        (P)
2. f_pred = rhs(t_{n+1}, y_pred)                           (E)
3. ``abm_correct(y, f_pred, f_hist, n_hist, dt, y_new)``   (C)
4. f_new = rhs(t_{n+1}, y_new); ``push_history(f_hist, f_new)`` (E)
"""

from __future__ import annotations

import numpy as np

from fowtsim._numerics import njit

# rows: order 1..4; columns: f_n, f_{n-1}, f_{n-2}, f_{n-3}
AB = np.array([[1.0, 0.0, 0.0, 0.0],
               [1.5, -0.5, 0.0, 0.0],
               [23 / 12, -16 / 12, 5 / 12, 0.0],
               [55 / 24, -59 / 24, 37 / 24, -9 / 24]])
# columns: f_{n+1}, f_n, f_{n-1}, f_{n-2} (order 1 row is the trapezoid, order 2)
AM = np.array([[0.5, 0.5, 0.0, 0.0],
               [5 / 12, 8 / 12, -1 / 12, 0.0],
               [9 / 24, 19 / 24, -5 / 24, 1 / 24],
               [9 / 24, 19 / 24, -5 / 24, 1 / 24]])
HISTORY = 4


@njit
def abm_predict(y, f_hist, n_hist, dt, ab, y_pred):
    """y_pred = y + dt sum_k AB[k] f_hist[k]; f_hist[0] is the latest derivative."""
    order = min(n_hist, 4)
    for i in range(y.size):
        acc = 0.0
        for k in range(order):
            acc += ab[order - 1, k] * f_hist[k, i]
        y_pred[i] = y[i] + dt * acc


@njit
def abm_correct(y, f_pred, f_hist, n_hist, dt, am, y_new):
    """y_new = y + dt (AM[0] f_pred + sum_k AM[k+1] f_hist[k])."""
    order = min(n_hist, 4)
    for i in range(y.size):
        acc = am[order - 1, 0] * f_pred[i]
        for k in range(min(order, 3)):
            acc += am[order - 1, k + 1] * f_hist[k, i]
        y_new[i] = y[i] + dt * acc


@njit
def push_history(f_hist, f_new):
    """Shift the derivative history by one and store ``f_new`` as the latest."""
    for k in range(f_hist.shape[0] - 1, 0, -1):
        for i in range(f_new.size):
            f_hist[k, i] = f_hist[k - 1, i]
    for i in range(f_new.size):
        f_hist[0, i] = f_new[i]
