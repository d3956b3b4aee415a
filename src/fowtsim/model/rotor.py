"""Rotor geometry and aerofoil data.

Units: SI and radians everywhere, except the aerofoil angle-of-attack grid which is
kept in degrees as every polar file writes it (``alpha_deg``).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from fowtsim.errors import ModelError

__all__ = ["ModelError"]  # re-exported: the model layer's error is the family's


def _as_1d(name: str, values, owner: str) -> np.ndarray:
    arr = np.asarray(values, dtype=float)
    if arr.ndim != 1:
        raise ModelError(f"{owner}: {name} must be one-dimensional, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        raise ModelError(f"{owner}: {name} contains non-finite values")
    arr.setflags(write=False)
    return arr


@dataclass(frozen=True)
class Airfoil:
    """Static lift, drag and moment coefficients of one aerofoil section.

    Parameters
    ----------
    name : str
        Label used in error messages and plots.
    alpha_deg : array
        Angle of attack [deg], strictly increasing.
    cl, cd, cm : array
        Lift, drag and pitching-moment coefficients [-] at ``alpha_deg``.
    reynolds : float or None
        Reynolds number of the table, if known.
    relative_thickness : float or None
        Thickness-to-chord ratio [-], if known.
    """

    name: str
    alpha_deg: np.ndarray
    cl: np.ndarray
    cd: np.ndarray
    cm: np.ndarray | None = None
    reynolds: float | None = None
    relative_thickness: float | None = None

    def __post_init__(self) -> None:
        owner = f"airfoil {self.name!r}"
        for key in ("alpha_deg", "cl", "cd"):
            object.__setattr__(self, key, _as_1d(key, getattr(self, key), owner))
        if self.cm is not None:
            object.__setattr__(self, "cm", _as_1d("cm", self.cm, owner))
        n = self.alpha_deg.size
        if n < 2:
            raise ModelError(f"{owner}: a polar needs at least 2 angle-of-attack points, got {n}")
        for key in ("cl", "cd") + (("cm",) if self.cm is not None else ()):
            if getattr(self, key).size != n:
                raise ModelError(
                    f"{owner}: {key} has {getattr(self, key).size} values but alpha has {n}"
                )
        if np.any(np.diff(self.alpha_deg) <= 0.0):
            raise ModelError(f"{owner}: angles of attack must be strictly increasing")
        if self.alpha_deg[0] > -180.0 + 1e-6 or self.alpha_deg[-1] < 180.0 - 1e-6:
            raise ModelError(
                f"{owner}: polar covers {self.alpha_deg[0]:g}..{self.alpha_deg[-1]:g} deg; "
                "the BEMT needs -180..180 deg (extrapolate the polar, e.g. with Viterna's method)"
            )


@dataclass(frozen=True)
class Blade:
    """Aerodynamic (and mass) description of one blade along its span.

    Parameters
    ----------
    span : array
        Distance along the pitch axis from the blade root [m], from 0 to the blade length.
    chord : array
        Chord [m] at ``span``.
    twist : array
        Aerodynamic twist [rad] at ``span`` (positive towards feather).
    airfoil_span : array
        Span positions [m] at which ``airfoils`` are defined; polars are interpolated
        linearly in span between them.
    airfoils : tuple of Airfoil
        Aerofoil tables at ``airfoil_span``.
    mass_span, mass_density : array
        Structural mass per unit length [kg/m] along the span [m], used for the rotor
        inertia; empty when the source gives no blade mass.
    precurve, presweep : array
        Offsets of the blade's reference line from the straight pitch axis at ``span``
        [m], empty for a straight blade. ``precurve`` is out of the coned rotor plane,
        positive downwind (AeroDyn's ``BlCrvAC``, windIO's reference axis x; the IEA
        15 MW bends 4 m upwind at the tip); ``presweep`` is in the plane, positive
        against the direction of rotation (AeroDyn's ``BlSwpAC``, windIO's y).
    """

    span: np.ndarray
    chord: np.ndarray
    twist: np.ndarray
    airfoil_span: np.ndarray
    airfoils: tuple[Airfoil, ...]
    mass_span: np.ndarray = field(default_factory=lambda: np.zeros(0))
    mass_density: np.ndarray = field(default_factory=lambda: np.zeros(0))
    precurve: np.ndarray = field(default_factory=lambda: np.zeros(0))
    presweep: np.ndarray = field(default_factory=lambda: np.zeros(0))

    def __post_init__(self) -> None:
        for key in ("span", "chord", "twist", "airfoil_span", "mass_span", "mass_density", "precurve", "presweep"):
            object.__setattr__(self, key, _as_1d(key, getattr(self, key), "blade"))
        if self.span.size < 2 or np.any(np.diff(self.span) <= 0):
            raise ModelError("blade: span stations must be at least 2 and strictly increasing")
        if self.chord.size != self.span.size or self.twist.size != self.span.size:
            raise ModelError("blade: chord and twist must have one value per span station")
        if np.any(self.chord <= 0):
            raise ModelError("blade: chord must be positive at every station")
        if len(self.airfoils) != self.airfoil_span.size or not self.airfoils:
            raise ModelError("blade: one airfoil per airfoil_span position is needed")
        if np.any(np.diff(self.airfoil_span) < 0):
            raise ModelError("blade: airfoil_span must be non-decreasing")
        if self.mass_span.size != self.mass_density.size:
            raise ModelError("blade: mass_span and mass_density differ in length")
        for key in ("precurve", "presweep"):
            if getattr(self, key).size not in (0, self.span.size):
                raise ModelError(f"blade: {key} must have one value per span station ({self.span.size}) "
                                 f"or none, got {getattr(self, key).size}")

    @property
    def is_curved(self) -> bool:
        """Whether the blade has a precurve or presweep."""
        return bool(np.any(self.precurve != 0.0) or np.any(self.presweep != 0.0))

    @property
    def length(self) -> float:
        """Blade length along the pitch axis [m]."""
        return float(self.span[-1] - self.span[0])


@dataclass(frozen=True)
class Rotor:
    """A rigid rotor: the blade, hub geometry and the orientation of the shaft.

    Parameters
    ----------
    blade : Blade
    n_blades : int
    hub_radius : float
        Distance from the rotor apex to the blade root along the blade [m].
    cone_angle : float
        Precone [rad]; positive tilts the blade tips upwind (away from the tower of an
        upwind rotor). OpenFAST writes this as ``PreCone = -4`` for the IEA 15 MW.
    shaft_tilt : float
        Shaft tilt [rad]; positive lifts the rotor (upwind) end of the shaft.
    apex_offset : tuple of float
        Position (x downwind, z up) of the rotor apex relative to the tower top [m].
    tower_top_height : float
        Height of the tower top (yaw bearing) above still water level or ground [m].
    air_density : float
        [kg/m^3]
    """

    blade: Blade
    n_blades: int
    hub_radius: float
    cone_angle: float
    shaft_tilt: float
    apex_offset: tuple[float, float]
    tower_top_height: float
    air_density: float = 1.225

    def __post_init__(self) -> None:
        if self.n_blades < 1:
            raise ModelError(f"rotor: n_blades must be >= 1, got {self.n_blades}")
        if self.hub_radius < 0:
            raise ModelError(f"rotor: hub_radius must be >= 0, got {self.hub_radius}")
        if self.air_density <= 0:
            raise ModelError(f"rotor: air_density must be positive, got {self.air_density}")

    @property
    def tip_radius(self) -> float:
        """Distance from the apex to the blade tip along the blade [m]."""
        return self.hub_radius + self.blade.length

    @property
    def swept_radius(self) -> float:
        """Radius of the swept disk, projected on the rotor plane [m]."""
        return self.tip_radius * float(np.cos(self.cone_angle))

    @property
    def swept_area(self) -> float:
        """Swept area used for Cp, Ct, Cq [m^2] (the coned disk projected on the rotor plane)."""
        return float(np.pi * self.swept_radius**2)

    @property
    def hub_height(self) -> float:
        """Height of the rotor apex above still water level or ground [m]."""
        return self.tower_top_height + self.apex_offset[1]
