"""Plain, frozen data describing a turbine. No physics, no file formats, no numba."""

from fowtsim.model.rotor import Airfoil, Blade, Rotor
from fowtsim.model.turbine import Drivetrain, OperatingLimits, Turbine

__all__ = ["Airfoil", "Blade", "Rotor", "Drivetrain", "OperatingLimits", "Turbine"]
