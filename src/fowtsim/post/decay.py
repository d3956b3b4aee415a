"""Natural period and damping ratio from a free-decay record."""

from __future__ import annotations

import numpy as np


def decay_period_damping(t: np.ndarray, x: np.ndarray, equilibrium: float,
                         max_cycles: int = 6) -> tuple[float, float, int]:
    """Period [s] and damping ratio [-] of a free decay about ``equilibrium``.

    The period is the mean spacing of successive maxima (interpolated by a parabola
    through each peak); the damping ratio comes from the logarithmic decrement
    delta = ln(x_k / x_{k+1}) averaged over the first ``max_cycles`` cycles,
    zeta = delta / sqrt(4 pi^2 + delta^2). Returns (nan, nan, 0) without two peaks.
    """
    d = np.asarray(x, float) - equilibrium
    t = np.asarray(t, float)
    i = np.nonzero((d[1:-1] > d[:-2]) & (d[1:-1] >= d[2:]) & (d[1:-1] > 0))[0] + 1
    # parabolic refinement of each maximum
    a, b, c = d[i - 1], d[i], d[i + 1]
    denom = a - 2 * b + c
    shift = np.where(denom != 0, 0.5 * (a - c) / np.where(denom != 0, denom, 1), 0.0)
    dt = t[1] - t[0]
    peak_t = t[i] + shift * dt
    peak_x = b - 0.25 * (a - c) * shift
    # ignore peaks lost in noise (below 2 % of the first)
    if peak_x.size:
        keep = peak_x > 0.02 * peak_x[0]
        peak_t, peak_x = peak_t[keep], peak_x[keep]
    peak_t, peak_x = peak_t[: max_cycles + 1], peak_x[: max_cycles + 1]
    if peak_t.size < 2:
        return float("nan"), float("nan"), 0
    period = float(np.mean(np.diff(peak_t)))
    delta = float(np.mean(np.log(peak_x[:-1] / peak_x[1:])))
    zeta = delta / np.sqrt(4 * np.pi**2 + delta**2)
    return period, float(zeta), int(peak_t.size - 1)
