"""fowtsim: fast coupled aero-hydro-mooring-servo simulation of floating offshore wind turbines.

The public API is imported lazily so that ``import fowtsim`` does no work (no numba
compilation, no file reading).
"""

from __future__ import annotations

__version__ = "0.1.0"

__all__ = ["load_turbine", "builtin_turbines", "__version__"]


def __getattr__(name: str):
    if name in ("load_turbine", "builtin_turbines"):
        from fowtsim.io import turbines

        return getattr(turbines, name)
    raise AttributeError(f"module 'fowtsim' has no attribute {name!r}")
