"""Numerical building blocks shared by the compiled kernels.

This is the only package that imports numba directly; kernels elsewhere import
:func:`njit` from here so that the compilation policy is set in one place.
"""

from fowtsim._numerics.jit import njit
from fowtsim._numerics.rotations import rotation_xyz
from fowtsim._numerics.tables import uniform_lookup, uniform_grid

__all__ = ["njit", "rotation_xyz", "uniform_lookup", "uniform_grid"]
