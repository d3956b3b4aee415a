"""The errors fowtsim raises, one family with four branches (depends on nothing).

- :class:`InputError`: an input (file, key, value) that cannot be used; the message names
  the file, the key and the value where there is one.
- :class:`ModelError`: model data or model choices that cannot work together (a platform
  without members for Morison drag, a controller step that differs from the simulation
  step, a turbine that cannot hold rated torque).
- :class:`SimulationError`: a run that went wrong (unstable, a mooring line or the static
  equilibrium that did not converge); it says when and where.
- :class:`DependencyError`: an optional package that a chosen model needs is missing;
  the message says how to install it.

Each keeps the builtin it specialises (ValueError, RuntimeError) as a second base, so code
that caught those still works. The command line catches :class:`FowtsimError` only: any
other exception is a bug and shows its traceback.
"""

from __future__ import annotations


class FowtsimError(Exception):
    """The base of every error fowtsim raises on purpose."""


class InputError(FowtsimError, ValueError):
    """An input that cannot be used."""


class ModelError(FowtsimError, ValueError):
    """Model data or model choices that cannot describe a working system."""


class SimulationError(FowtsimError, RuntimeError):
    """A simulation that failed (unstable, not converged)."""


class DependencyError(FowtsimError, RuntimeError):
    """A package a chosen model needs is not installed."""
