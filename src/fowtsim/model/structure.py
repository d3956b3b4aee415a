"""The turbine's structure above the platform as rigid bodies: the tower's distributed
mass, the nacelle and the rotor, where the structural load channels are cut (tower base,
yaw bearing, low-speed shaft) and where the nacelle's accelerometer sits.

Positions are in the platform frame with the platform at rest (x downwind, z up, from
the platform's reference point at the still-water level), as in ElastoDyn.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fowtsim.errors import ModelError


@dataclass(frozen=True)
class PointMasses:
    """Rigid point masses with their own inertia about their centres.

    mass : (n,) [kg]; position : (n, 3) [m], platform frame at rest; inertia : (n, 3, 3)
    [kg m^2] about each centre, platform axes.
    """

    mass: np.ndarray
    position: np.ndarray
    inertia: np.ndarray

    def __post_init__(self) -> None:
        n = np.asarray(self.mass).size
        for key, shape in (("mass", (n,)), ("position", (n, 3)), ("inertia", (n, 3, 3))):
            arr = np.asarray(getattr(self, key), float)
            if arr.shape != shape or not np.all(np.isfinite(arr)):
                raise ModelError(f"point masses: {key} must be finite with shape {shape}, got {arr.shape}")
            object.__setattr__(self, key, arr)
        if np.any(self.mass < 0):
            raise ModelError("point masses: masses must be >= 0")

    @classmethod
    def empty(cls) -> "PointMasses":
        return cls(np.zeros(0), np.zeros((0, 3)), np.zeros((0, 3, 3)))

    def __add__(self, other: "PointMasses") -> "PointMasses":
        return PointMasses(np.concatenate([self.mass, other.mass]), np.vstack([self.position, other.position]),
                           np.concatenate([self.inertia, other.inertia]))

    @property
    def total(self) -> float:
        return float(self.mass.sum())

    @property
    def centre(self) -> np.ndarray:
        """Centre of mass [m]."""
        return (self.mass[:, None] * self.position).sum(axis=0) / self.mass.sum()


@dataclass(frozen=True)
class TurbineStructure:
    """The rigid tower, nacelle and rotor of a turbine (ElastoDyn's with its rigid-tower,
    rigid-blade degrees of freedom off).

    tower_base_height, tower_top_height : heights of the tower base (``TowerBsHt``) and of
        the yaw bearing (``TowerHt``) above the platform's reference point [m].
    tower : the tower's distributed mass as strips between the base and the top.
    yaw_bearing : the yaw bearing's mass at the tower top (below the cut of the yaw-bearing
        loads, as ElastoDyn counts it).
    nacelle : the nacelle (above the yaw bearing, not turning with the rotor).
    rotor : hub and blades, at azimuth 0 (the three blades make the mass distribution the
        same at any azimuth for the loads below the shaft).
    spin_inertia : the turning parts' angular momentum per unit rotor speed [kg m^2]
        (blades and hub, and the generator's own times the gear ratio), for the
        gyroscopic moment.
    imu_position : the nacelle accelerometer (``NcIMUxn``, ``NcIMUyn``, ``NcIMUzn``) [m].
    """

    tower_base_height: float
    tower_top_height: float
    tower: PointMasses
    yaw_bearing: PointMasses
    nacelle: PointMasses
    rotor: PointMasses
    spin_inertia: float
    imu_position: np.ndarray
    source: str = ""

    def __post_init__(self) -> None:
        if not self.tower_top_height > self.tower_base_height:
            raise ModelError(f"structure: the tower top ({self.tower_top_height} m) must be above its base "
                             f"({self.tower_base_height} m)")
        object.__setattr__(self, "imu_position", np.asarray(self.imu_position, float).reshape(3))

    @property
    def above_tower_base(self) -> PointMasses:
        return self.tower + self.yaw_bearing + self.nacelle + self.rotor

    @property
    def above_yaw_bearing(self) -> PointMasses:
        return self.nacelle + self.rotor

    @property
    def mass(self) -> float:
        """Tower, nacelle and rotor [kg]."""
        return self.above_tower_base.total
