"""The whole turbine as far as rotor aerodynamics and control need it."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fowtsim.model.rotor import ModelError, Rotor
from fowtsim.model.structure import TurbineStructure


@dataclass(frozen=True)
class Drivetrain:
    """Direct-drive or geared drivetrain, rigid.

    Parameters
    ----------
    gearbox_ratio : float
        High-speed over low-speed shaft speed [-] (1 for direct drive).
    generator_efficiency : float
        Electrical over mechanical power [-].
    generator_inertia : float
        Generator inertia about the high-speed shaft [kg m^2].
    hub_inertia : float
        Hub inertia about the shaft axis [kg m^2].
    hub_mass : float
        [kg]
    """

    gearbox_ratio: float = 1.0
    generator_efficiency: float = 1.0
    generator_inertia: float = 0.0
    hub_inertia: float = 0.0
    hub_mass: float = 0.0

    def __post_init__(self) -> None:
        if self.gearbox_ratio <= 0:
            raise ModelError(f"drivetrain: gearbox_ratio must be positive, got {self.gearbox_ratio}")
        if not 0 < self.generator_efficiency <= 1:
            raise ModelError(
                f"drivetrain: generator_efficiency must be in (0, 1], got {self.generator_efficiency}"
            )


@dataclass(frozen=True)
class OperatingLimits:
    """Rated values and actuator limits that define the steady-state schedule.

    All speeds are rotor (low-speed shaft) speeds in rad/s, angles in rad, torques are
    generator torques on the low-speed shaft in N m.
    """

    rated_power: float
    rated_rotor_speed: float
    min_rotor_speed: float
    optimal_tsr: float
    rated_generator_torque: float
    max_generator_torque: float
    min_pitch: float = 0.0
    max_pitch: float = np.deg2rad(25.0)
    max_pitch_rate: float = np.deg2rad(2.0)
    max_torque_rate: float = 4.5e6
    cut_in_wind_speed: float = 3.0
    cut_out_wind_speed: float = 25.0

    def __post_init__(self) -> None:
        if not 0 < self.min_rotor_speed <= self.rated_rotor_speed:
            raise ModelError(
                "limits: need 0 < min_rotor_speed <= rated_rotor_speed, got "
                f"{self.min_rotor_speed} and {self.rated_rotor_speed} rad/s"
            )
        if self.min_pitch >= self.max_pitch:
            raise ModelError(
                f"limits: min_pitch {self.min_pitch} rad must be below max_pitch {self.max_pitch} rad"
            )
        if not 0 < self.cut_in_wind_speed < self.cut_out_wind_speed:
            raise ModelError("limits: need 0 < cut_in_wind_speed < cut_out_wind_speed")
        for key in ("rated_power", "optimal_tsr", "rated_generator_torque", "max_pitch_rate",
                    "max_torque_rate"):
            if getattr(self, key) <= 0:
                raise ModelError(f"limits: {key} must be positive, got {getattr(self, key)}")


@dataclass(frozen=True)
class Turbine:
    """Rotor, drivetrain and operating limits of one turbine, with its provenance."""

    name: str
    rotor: Rotor
    drivetrain: Drivetrain
    limits: OperatingLimits
    source: Path | None = None
    structure: TurbineStructure | None = None  # tower, nacelle, rotor masses (for the structural loads)

    @property
    def blade_inertia(self) -> float:
        """Inertia of one blade about the shaft axis [kg m^2] (0 if no mass data)."""
        blade = self.rotor.blade
        if blade.mass_span.size < 2:
            return 0.0
        distance = (self.rotor.hub_radius + blade.mass_span) * np.cos(self.rotor.cone_angle)
        return float(np.trapezoid(blade.mass_density * distance**2, blade.mass_span))

    @property
    def rotor_inertia(self) -> float:
        """Drivetrain inertia about the low-speed shaft for Eq. (9) [kg m^2].

        Blades + hub + generator, the generator inertia reflected through the gearbox.
        """
        d = self.drivetrain
        return (
            self.rotor.n_blades * self.blade_inertia
            + d.hub_inertia
            + d.generator_inertia * d.gearbox_ratio**2
        )
