"""Numerical building blocks shared by the compiled kernels.

This is the only package that imports numba directly; kernels elsewhere import
:func:`njit` from here so that the compilation policy is set in one place.
"""

from fowtsim._numerics.jit import (atomic_load, atomic_store, borrowed, compare_exchange, cycle_counter,
                                   dispatch_on_first, fetch_add, njit, prange, set_threads, spin_pause, thread_yield,
                                   unliteral, wait_pass)
from fowtsim._numerics.rotations import rotation_xyz
from fowtsim._numerics.tables import uniform_grid, uniform_lookup, uniform_lookup_pair

__all__ = ["atomic_load", "atomic_store", "compare_exchange", "spin_pause", "thread_yield", "unliteral", "wait_pass", "borrowed", "cycle_counter", "dispatch_on_first", "fetch_add", "njit", "prange", "set_threads", "rotation_xyz", "uniform_lookup", "uniform_lookup_pair", "uniform_grid"]
