"""Look-ups in tables sampled on uniform grids: O(1) per call, no search."""

from __future__ import annotations

import numpy as np

from fowtsim._numerics.jit import njit


def uniform_grid(start: float, stop: float, step: float) -> np.ndarray:
    """Return the uniform grid ``start, start+step, ..., stop`` (``stop`` included).

    Raises ``ValueError`` if ``(stop - start)/step`` is not an integer to 1e-9.
    """
    n = (stop - start) / step
    if step <= 0.0 or abs(n - round(n)) > 1e-9:
        raise ValueError(f"grid {start}..{stop} is not a whole number of steps of {step}")
    return start + step * np.arange(int(round(n)) + 1)


@njit
def uniform_lookup(table: np.ndarray, row: int, x0: float, inv_dx: float, x: float) -> float:
    """Linear interpolation in ``table[row, :]`` sampled at ``x0 + k/inv_dx``.

    Values outside the grid take the end values (the BEMT polars cover -pi..pi, so
    this only guards against round-off at the ends).
    """
    n = table.shape[1]
    s = (x - x0) * inv_dx
    if s <= 0.0:
        return table[row, 0]
    k = int(s)
    if k >= n - 1:
        return table[row, n - 1]
    w = s - k
    # k >= 0 here: an unsigned index keeps numba's negative-index wraparound out of the hot loop
    k0 = np.uint64(k)
    return table[row, k0] * (1.0 - w) + table[row, k0 + np.uint64(1)] * w


@njit
def uniform_lookup_pair(table_a: np.ndarray, table_b: np.ndarray, row: int, x0: float, inv_dx: float,
                        x: float) -> tuple[float, float]:
    """:func:`uniform_lookup` in two tables on the same grid (lift and drag): the index
    and weight are found once. The same arithmetic, so the same values."""
    n = table_a.shape[1]
    s = (x - x0) * inv_dx
    if s <= 0.0:
        return table_a[row, 0], table_b[row, 0]
    k = int(s)
    if k >= n - 1:
        return table_a[row, n - 1], table_b[row, n - 1]
    w = s - k
    k0 = np.uint64(k)
    k1 = k0 + np.uint64(1)
    return (table_a[row, k0] * (1.0 - w) + table_a[row, k1] * w,
            table_b[row, k0] * (1.0 - w) + table_b[row, k1] * w)
