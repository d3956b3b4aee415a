"""Damping of a load against an imposed harmonic motion (the paper's Figs. 14 and 18):
the load's component in phase with the velocity."""

from __future__ import annotations

import numpy as np


def harmonic_amplitude(t: np.ndarray, x: np.ndarray, frequency: float, start: float = 0.0) -> complex:
    """Complex amplitude X of x(t) ~ Re(X exp(i 2 pi f t)) over the whole periods after
    ``start`` (the mean removed)."""
    t = np.asarray(t, float)
    x = np.asarray(x, float)
    if not frequency > 0:
        raise ValueError(f"frequency must be positive, got {frequency}")
    period = 1.0 / frequency
    n_periods = int(np.floor((t[-1] - start) / period + 1e-9))
    if n_periods < 1:
        raise ValueError(f"less than one period of {period:g} s after t = {start:g} s")
    dt = t[1] - t[0]
    n = int(round(n_periods * period / dt))
    window = slice(np.searchsorted(t, start - 1e-9), None)
    tw, xw = t[window][:n], x[window][:n]
    phase = np.exp(-2j * np.pi * frequency * tw)
    return 2.0 * np.mean((xw - xw.mean()) * phase)


def harmonic_damping(t: np.ndarray, load: np.ndarray, velocity: np.ndarray, frequency: float,
                     start: float = 0.0) -> tuple[float, float]:
    """(c, k_w) with load ~ -c v - k_w x about its mean, from the components of the load
    in phase with the velocity v (c: damping [load per unit velocity], positive when the
    load opposes the motion) and with the displacement (k_w: stiffness and inertia at this
    frequency, k - m w^2)."""
    f_hat = harmonic_amplitude(t, load, frequency, start)
    v_hat = harmonic_amplitude(t, velocity, frequency, start)
    ratio = f_hat / v_hat  # = -c - k_w / (i w): x_hat = v_hat / (i w)
    w = 2 * np.pi * frequency
    return float(-ratio.real), float(ratio.imag * w)
