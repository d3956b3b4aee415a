"""Radiation: the Cummins equation's memory term (paper Eq. 2, F_rad).

F_rad(t) = -A_inf xi''(t) - int_0^T K(tau) xi'(t - tau) dtau, with the retardation
kernel K(t) = (2/pi) int_0^inf B(omega) cos(omega t) d omega (Cummins 1962; Ogilvie 1964).

We evaluate the convolution directly, compiled, with the trapezoidal rule on the
simulation step (a fitted state-space model would be cheaper per step but adds a fit
error and a fitting step per database; the direct sum over the kernel's non-zero terms
costs a few microseconds here and is exact to the quadrature). Only the (i, j) pairs
whose kernel is not negligible are kept.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fowtsim._numerics import njit
from fowtsim.model.platform import HydroDatabase


def retardation_kernel(hydro: HydroDatabase, t: np.ndarray, n_omega: int = 4000) -> np.ndarray:
    """K(t) of shape (nt, 6, 6) from B(omega), by the cosine transform.

    B is interpolated linearly on a fine uniform grid from 0 (where B = 0) to the last
    database frequency and taken as zero beyond it, as HydroDyn does.
    """
    w_data = np.concatenate([[0.0], hydro.omega])
    b_data = np.concatenate([np.zeros((1, 6, 6)), hydro.radiation_damping])
    w = np.linspace(0.0, w_data[-1], n_omega)
    b = np.empty((n_omega, 6, 6))
    for i in range(6):
        for j in range(6):
            b[:, i, j] = np.interp(w, w_data, b_data[:, i, j])
    weights = np.full(n_omega, w[1] - w[0])
    weights[[0, -1]] *= 0.5
    cos = np.cos(np.outer(np.asarray(t, float), w)) * weights
    return (2 / np.pi) * np.einsum("tw,wij->tij", cos, b)


def added_mass_from_kernel(kernel: np.ndarray, dt: float, added_mass_inf: np.ndarray,
                           omega: np.ndarray) -> np.ndarray:
    """A(omega) = A_inf - (1/omega) int_0^T K(t) sin(omega t) dt (Ogilvie's relation),
    a check that the kernel carries the database's frequency dependence."""
    t = np.arange(kernel.shape[0]) * dt
    weights = np.full(t.size, dt)
    weights[[0, -1]] *= 0.5
    sin = np.sin(np.outer(omega, t)) * weights
    return added_mass_inf[None] - np.einsum("wt,tij->wij", sin, kernel) / omega[:, None, None]


@dataclass(frozen=True, eq=False)
class RadiationMemory:
    """The retardation kernel sampled at the simulation step, packed for the kernel.

    kernel[k, p] = K_{row[p], col[p]}(k dt) for the kept pairs p; trapezoid weights are
    folded in (the lag-0 term carries dt/2, the last lag dt/2).
    """

    dt: float
    row: np.ndarray
    col: np.ndarray
    kernel: np.ndarray
    duration: float

    @staticmethod
    def build(hydro: HydroDatabase, dt: float, duration: float = 60.0,
              relative_tolerance: float = 1e-4) -> RadiationMemory:
        n = int(round(duration / dt))
        t = np.arange(n + 1) * dt
        k = retardation_kernel(hydro, t)
        scale = np.abs(k).max(axis=0)
        keep = scale > relative_tolerance * scale.max()
        rows, cols = np.nonzero(keep)
        w = np.full(n + 1, dt)
        w[[0, -1]] *= 0.5
        return RadiationMemory(dt=dt, row=rows.astype(np.int64), col=cols.astype(np.int64),
                               kernel=np.ascontiguousarray(k[:, rows, cols] * w[:, None]),
                               duration=n * dt)

    @property
    def n_lags(self) -> int:
        return self.kernel.shape[0]

    def empty_history(self) -> np.ndarray:
        """Ring buffer of past velocities (n_lags, 6), all zero (the body starts at rest)."""
        return np.zeros((self.n_lags, 6))

    def by_force_row(self) -> tuple[np.ndarray, np.ndarray]:
        """The kernel packed two pairs to a force DOF, for :func:`memory_force_history`'s
        unrolled sum: (``row_kernel`` (n_lags * 12,), ``row_col`` (12,) uint64), where
        ``row_kernel[12 m + 2 d + s]`` is the kernel at lag m of the s-th kept pair whose
        force DOF is d (in the pairs' order) and ``row_col[2 d + s]`` its velocity DOF; a
        DOF with fewer than two pairs is padded with zero kernels. Empty arrays when a DOF
        has more than two pairs (the general sum serves then)."""
        counts = np.bincount(self.row, minlength=6)
        if counts.max(initial=0) > 2:
            return np.zeros(0), np.zeros(0, np.uint64)
        kernel = np.zeros((self.n_lags, 6, 2))
        col = np.zeros((6, 2), np.uint64)
        filled = np.zeros(6, np.int64)
        for p, (d, c) in enumerate(zip(self.row, self.col)):
            kernel[:, d, filled[d]] = self.kernel[:, p]
            col[d, filled[d]] = c
            filled[d] += 1
        return kernel.reshape(-1), col.reshape(-1)


@njit
def memory_force_history(kernel, row, col, row_kernel, row_col, history, head, out):
    """The part of the memory force that uses past velocities (lags 1..n_lags-1).

    ``history[(head - m) % n]`` is the velocity m steps before the step being computed
    (m = 1 the latest stored). Writes -sum into ``out`` (6,). ``row_kernel``, ``row_col``:
    :meth:`RadiationMemory.by_force_row`, or empty for the general sum over the pairs.
    """
    if row_col.size == 12:
        _memory_two_pairs_a_row(row_kernel, row_col, history, head, out)
        return
    n = kernel.shape[0]
    for d in range(6):
        out[d] = 0.0
    # slot = (head - m) mod n, stepped down and wrapped: a remainder per lag is an integer
    # division, which cost as much as the lag's products
    slot = head
    for m in range(1, n):
        slot -= 1
        if slot < 0:
            slot += n
        for p in range(row.size):
            out[row[p]] -= kernel[m, p] * history[slot, col[p]]


@njit
def _memory_two_pairs_a_row(row_kernel, row_col, history, head, out):
    """:func:`memory_force_history` with at most two pairs a force DOF (VolturnUS-S and
    most hulls: surge-pitch and sway-roll are the couplings), each DOF's sum in a register.
    Every DOF's terms come in the order of the general sum (lag by lag, its pairs in
    turn; a padded pair adds -0 x v, exactly nothing), so the same bits. The general sum
    went through ``out`` in memory: a store and a reload per term, the sum's chain waiting
    on store forwarding (11.0-11.7 us a call for the 917 lags of VolturnUS-S at the
    benchmark's step; 4.2-4.3 us so, 2026-12-22)."""
    n = history.shape[0]
    u = np.uint64
    c00, c01, c10, c11, c20, c21 = row_col[0], row_col[1], row_col[2], row_col[3], row_col[4], row_col[5]
    c30, c31, c40, c41, c50, c51 = row_col[6], row_col[7], row_col[8], row_col[9], row_col[10], row_col[11]
    f0 = f1 = f2 = f3 = f4 = f5 = 0.0
    slot = head
    for m in range(1, n):
        slot -= 1
        if slot < 0:
            slot += n
        k = u(12 * m)  # unsigned: no negative-index wraparound compiled into the loads
        s = u(slot)
        f0 = f0 - row_kernel[k] * history[s, c00]
        f0 = f0 - row_kernel[k + u(1)] * history[s, c01]
        f1 = f1 - row_kernel[k + u(2)] * history[s, c10]
        f1 = f1 - row_kernel[k + u(3)] * history[s, c11]
        f2 = f2 - row_kernel[k + u(4)] * history[s, c20]
        f2 = f2 - row_kernel[k + u(5)] * history[s, c21]
        f3 = f3 - row_kernel[k + u(6)] * history[s, c30]
        f3 = f3 - row_kernel[k + u(7)] * history[s, c31]
        f4 = f4 - row_kernel[k + u(8)] * history[s, c40]
        f4 = f4 - row_kernel[k + u(9)] * history[s, c41]
        f5 = f5 - row_kernel[k + u(10)] * history[s, c50]
        f5 = f5 - row_kernel[k + u(11)] * history[s, c51]
    out[0] = f0
    out[1] = f1
    out[2] = f2
    out[3] = f3
    out[4] = f4
    out[5] = f5


@njit
def memory_force_add_current(kernel, row, col, velocity, out):
    """Add the lag-0 term -K(0) dt/2 v(t) to ``out``."""
    for p in range(row.size):
        out[row[p]] -= kernel[0, p] * velocity[col[p]]
