"""The floating platform as plain data: rigid-body mass, hydrodynamic database,
Morison members and mooring lines (paper Section 2.1, Eqs. 1-2).

Coordinates follow OpenFAST/WAMIT: x downwind, z up, origin on the platform
centreline at the still-water level (the platform reference point). DOFs are
ordered surge, sway, heave, roll, pitch, yaw; SI units and radians throughout.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from fowtsim.model.choices import DOF_NAMES
from fowtsim.model.rotor import ModelError

__all__ = ["DOF_NAMES"]  # re-exported: the DOF order of every state


def skew(r: np.ndarray) -> np.ndarray:
    """The cross-product matrix S(r) with S(r) v = r x v."""
    return np.array([[0.0, -r[2], r[1]], [r[2], 0.0, -r[0]], [-r[1], r[0], 0.0]])


def _matrix(name: str, value, shape: tuple[int, ...], owner: str) -> np.ndarray:
    a = np.asarray(value, dtype=float)
    if a.shape != shape:
        raise ModelError(f"{owner}: {name} must have shape {shape}, got {a.shape}")
    if not np.all(np.isfinite(a)):
        raise ModelError(f"{owner}: {name} holds non-finite values")
    return a


@dataclass(frozen=True, eq=False)
class RigidBodyMass:
    """Mass properties of the whole floating system (platform, tower and RNA).

    Attributes
    ----------
    mass : total mass [kg]
    center_of_mass : CoM from the reference point [m], shape (3,)
    inertia_cm : inertia tensor about the CoM [kg m^2], shape (3, 3)
    """

    mass: float
    center_of_mass: np.ndarray
    inertia_cm: np.ndarray
    source: str = ""

    def __post_init__(self) -> None:
        if not self.mass > 0:
            raise ModelError(f"RigidBodyMass: mass must be positive, got {self.mass}")
        object.__setattr__(self, "center_of_mass",
                           _matrix("center_of_mass", self.center_of_mass, (3,), "RigidBodyMass"))
        inertia = _matrix("inertia_cm", self.inertia_cm, (3, 3), "RigidBodyMass")
        if not np.allclose(inertia, inertia.T) or np.any(np.linalg.eigvalsh(inertia) <= 0):
            raise ModelError("RigidBodyMass: inertia_cm must be symmetric positive definite")
        object.__setattr__(self, "inertia_cm", inertia)

    def matrix(self) -> np.ndarray:
        """The 6x6 rigid-body mass matrix M of Eq. (1) about the reference point."""
        m, r = self.mass, self.center_of_mass
        s = skew(r)
        out = np.zeros((6, 6))
        out[:3, :3] = m * np.eye(3)
        out[:3, 3:] = -m * s
        out[3:, :3] = m * s
        out[3:, 3:] = self.inertia_cm - m * s @ s  # parallel axis: I_O = I_G + m (r.r I - r r^T)
        return out

    @staticmethod
    def from_point_masses(masses: np.ndarray, positions: np.ndarray,
                          own_inertia: np.ndarray | None = None, source: str = "") -> RigidBodyMass:
        """Combine point masses (n,), positions (n, 3) and their own inertias (n, 3, 3)
        about their centres into one body."""
        masses = np.asarray(masses, float)
        positions = np.asarray(positions, float)
        m = masses.sum()
        cm = (masses[:, None] * positions).sum(axis=0) / m
        inertia = np.zeros((3, 3))
        for k in range(masses.size):
            d = positions[k] - cm
            inertia += masses[k] * (d @ d * np.eye(3) - np.outer(d, d))
            if own_inertia is not None:
                inertia += own_inertia[k]
        return RigidBodyMass(mass=m, center_of_mass=cm, inertia_cm=inertia, source=source)


@dataclass(frozen=True, eq=False)
class HydroDatabase:
    """Dimensional first-order potential-flow coefficients of one body.

    Complex amplitudes follow the WAMIT convention, e^{+i omega t}: a unit wave
    eta = Re{e^{i (omega t - k (x cos(beta) + y sin(beta)))}} gives the force
    Re{X e^{i omega t}} on the body at rest at the origin.

    Attributes
    ----------
    omega : wave frequencies [rad/s], increasing, shape (nw,)
    added_mass : A(omega) [kg, kg m, kg m^2], shape (nw, 6, 6)
    radiation_damping : B(omega) [N s/m, ...], shape (nw, 6, 6)
    added_mass_inf : A(infinity), shape (6, 6)
    added_mass_zero : A(0) or None when the source has no zero-frequency limit
    wave_heading : headings beta [rad], increasing, shape (nb,)
    excitation : X(omega, beta) per unit wave amplitude [N/m, N m/m], shape (nw, nb, 6)
    hydrostatic_stiffness : C [N/m, N/rad, N m/rad] without gravity terms, shape (6, 6)
    displaced_volume : V0 [m^3]
    center_of_buoyancy : [m], shape (3,)
    """

    omega: np.ndarray
    added_mass: np.ndarray
    radiation_damping: np.ndarray
    added_mass_inf: np.ndarray
    added_mass_zero: np.ndarray | None
    wave_heading: np.ndarray
    excitation: np.ndarray
    hydrostatic_stiffness: np.ndarray
    displaced_volume: float
    center_of_buoyancy: np.ndarray
    water_density: float = 1025.0
    gravity: float = 9.80665
    water_depth: float = np.inf
    source: str = ""

    def __post_init__(self) -> None:
        owner = "HydroDatabase"
        omega = np.asarray(self.omega, float)
        if omega.ndim != 1 or omega.size < 3 or np.any(np.diff(omega) <= 0) or omega[0] <= 0:
            raise ModelError(f"{owner}: omega must be >= 3 increasing positive frequencies")
        nw = omega.size
        nb = np.asarray(self.wave_heading).size
        object.__setattr__(self, "omega", omega)
        object.__setattr__(self, "added_mass", _matrix("added_mass", self.added_mass, (nw, 6, 6), owner))
        object.__setattr__(self, "radiation_damping",
                           _matrix("radiation_damping", self.radiation_damping, (nw, 6, 6), owner))
        object.__setattr__(self, "added_mass_inf",
                           _matrix("added_mass_inf", self.added_mass_inf, (6, 6), owner))
        if self.added_mass_zero is not None:
            object.__setattr__(self, "added_mass_zero",
                               _matrix("added_mass_zero", self.added_mass_zero, (6, 6), owner))
        object.__setattr__(self, "wave_heading", np.asarray(self.wave_heading, float).reshape(nb))
        exc = np.asarray(self.excitation, complex)
        if exc.shape != (nw, nb, 6):
            raise ModelError(f"{owner}: excitation must have shape {(nw, nb, 6)}, got {exc.shape}")
        object.__setattr__(self, "excitation", exc)
        object.__setattr__(self, "hydrostatic_stiffness",
                           _matrix("hydrostatic_stiffness", self.hydrostatic_stiffness, (6, 6), owner))
        object.__setattr__(self, "center_of_buoyancy",
                           _matrix("center_of_buoyancy", self.center_of_buoyancy, (3,), owner))
        if not self.displaced_volume > 0:
            raise ModelError(f"{owner}: displaced_volume must be positive")

    def excitation_at_heading(self, heading: float) -> np.ndarray:
        """X(omega) at one heading [rad], interpolated linearly in heading, shape (nw, 6)."""
        beta = np.asarray(self.wave_heading)
        h = (heading + np.pi) % (2 * np.pi) - np.pi
        if beta.size == 1:
            if abs(h - beta[0]) > 1e-9:
                raise ModelError(f"HydroDatabase: no excitation data for heading "
                                 f"{np.rad2deg(heading):.1f} deg (only {np.rad2deg(beta[0]):.1f})")
            return self.excitation[:, 0, :]
        if not beta[0] - 1e-9 <= h <= beta[-1] + 1e-9:
            raise ModelError(f"HydroDatabase: heading {np.rad2deg(heading):.1f} deg outside the "
                             f"data {np.rad2deg(beta[0]):.1f}..{np.rad2deg(beta[-1]):.1f} deg")
        j = int(np.clip(np.searchsorted(beta, h) - 1, 0, beta.size - 2))
        w = (h - beta[j]) / (beta[j + 1] - beta[j])
        return (1 - w) * self.excitation[:, j, :] + w * self.excitation[:, j + 1, :]


@dataclass(frozen=True)
class Member:
    """A submerged member for Morison drag (strip theory) and for the BEM mesh.

    ``end_a`` and ``end_b`` are in the body frame [m]. A circular member has a
    ``diameter``; a rectangular one has ``side_a`` (along the section axis e_a, the
    horizontal normal to the member for a horizontal or inclined member, x for a
    vertical one) and ``side_b`` (along e_b = axis x e_a, upwards for a horizontal
    member); ``diameter`` then holds the diameter of the circle of equal area.
    """

    name: str
    end_a: tuple[float, float, float]
    end_b: tuple[float, float, float]
    diameter: float
    drag_coefficient: float
    added_mass_coefficient: float = 1.0
    shape: str = "circular"
    side_a: float = 0.0
    side_b: float = 0.0

    def __post_init__(self) -> None:
        if self.shape not in ("circular", "rectangular"):
            raise ModelError(f"Member {self.name}: shape must be circular or rectangular, got {self.shape!r}")
        if self.shape == "rectangular":
            if not (self.side_a > 0 and self.side_b > 0):
                raise ModelError(f"Member {self.name}: rectangular sides must be positive")
        if not self.diameter > 0:
            raise ModelError(f"Member {self.name}: diameter must be positive, got {self.diameter}")
        if self.drag_coefficient < 0:
            raise ModelError(f"Member {self.name}: drag coefficient must be >= 0")
        if np.allclose(self.end_a, self.end_b):
            raise ModelError(f"Member {self.name}: end points coincide")

    @staticmethod
    def rectangular(name: str, end_a, end_b, side_a: float, side_b: float, drag_coefficient: float,
                    added_mass_coefficient: float = 1.0) -> Member:
        return Member(name, tuple(end_a), tuple(end_b), float(2 * np.sqrt(side_a * side_b / np.pi)),
                      drag_coefficient, added_mass_coefficient, "rectangular", side_a, side_b)

    def section_axes(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Unit vectors (axis, e_a, e_b) of the member in the body frame."""
        a, b = np.asarray(self.end_a, float), np.asarray(self.end_b, float)
        u = (b - a) / np.linalg.norm(b - a)
        e_a = np.cross([0.0, 0.0, 1.0], u)
        if np.linalg.norm(e_a) < 1e-9:  # vertical member
            e_a = np.array([1.0, 0.0, 0.0])
        e_a /= np.linalg.norm(e_a)
        return u, e_a, np.cross(u, e_a)

    def half_extent(self) -> float:
        """Largest distance of the section boundary from the axis [m]."""
        if self.shape == "rectangular":
            return 0.5 * float(np.hypot(self.side_a, self.side_b))
        return 0.5 * self.diameter

    def contains(self, points: np.ndarray, margin: float = 1e-6) -> np.ndarray:
        """Which points (n, 3) lie strictly inside the member."""
        a = np.asarray(self.end_a, float)
        u, e_a, e_b = self.section_axes()
        length = float(np.linalg.norm(np.asarray(self.end_b, float) - a))
        rel = np.atleast_2d(points) - a
        s = rel @ u
        along = (s > margin) & (s < length - margin)
        if self.shape == "rectangular":
            return along & (np.abs(rel @ e_a) < 0.5 * self.side_a - margin) \
                & (np.abs(rel @ e_b) < 0.5 * self.side_b - margin)
        radial = np.linalg.norm(rel - np.outer(s, u), axis=1)
        return along & (radial < 0.5 * self.diameter - margin)


@dataclass(frozen=True)
class MooringLineType:
    """Properties of a mooring line type [SI]. ``diameter`` is the volume-equivalent one."""

    name: str
    diameter: float
    mass_per_length: float
    axial_stiffness: float
    seabed_friction: float = 0.0

    def __post_init__(self) -> None:
        for key in ("diameter", "mass_per_length", "axial_stiffness"):
            if not getattr(self, key) > 0:
                raise ModelError(f"MooringLineType {self.name}: {key} must be positive")

    def wet_weight(self, water_density: float, gravity: float) -> float:
        """Submerged weight per unit length [N/m]."""
        return (self.mass_per_length - water_density * np.pi * self.diameter**2 / 4) * gravity


@dataclass(frozen=True)
class MooringLine:
    """One line from a fixed anchor (global frame) to a fairlead (body frame) [m]."""

    anchor: tuple[float, float, float]
    fairlead: tuple[float, float, float]
    unstretched_length: float
    line_type: MooringLineType

    def __post_init__(self) -> None:
        if not self.unstretched_length > 0:
            raise ModelError("MooringLine: unstretched_length must be positive")


@dataclass(frozen=True)
class MooringSystem:
    lines: tuple[MooringLine, ...]
    water_depth: float
    source: str = ""

    def __post_init__(self) -> None:
        if not self.lines:
            raise ModelError("MooringSystem: no lines")
        for i, line in enumerate(self.lines):
            if line.anchor[2] < -self.water_depth - 1e-6:
                raise ModelError(f"MooringSystem: line {i + 1} anchor below the seabed")


@dataclass(frozen=True, eq=False)
class Platform:
    """A floating system ready for the time-domain model of Eqs. (1)-(2).

    ``additional_*`` are the HydroDyn-style extra matrices (``AddF0``, ``AddCLin``,
    ``AddBLin``, ``AddBQuad``); which drag model is used (members or the quadratic
    matrix) is a choice of the case, never both by default.
    """

    name: str
    mass: RigidBodyMass
    hydro: HydroDatabase
    members: tuple[Member, ...]
    mooring: MooringSystem | None
    water_depth: float
    draft: float
    additional_preload: np.ndarray = field(default_factory=lambda: np.zeros(6))
    additional_stiffness: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))
    additional_linear_damping: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))
    additional_quadratic_damping: np.ndarray = field(default_factory=lambda: np.zeros((6, 6)))
    source: Path | None = None

    def __post_init__(self) -> None:
        if not self.water_depth > self.draft > 0:
            raise ModelError(f"Platform {self.name}: water depth {self.water_depth} m must exceed "
                             f"the draft {self.draft} m")
        object.__setattr__(self, "additional_preload",
                           _matrix("additional_preload", self.additional_preload, (6,), "Platform"))
        for key in ("additional_stiffness", "additional_linear_damping",
                    "additional_quadratic_damping"):
            object.__setattr__(self, key, _matrix(key, getattr(self, key), (6, 6), "Platform"))

    def replace(self, **changes) -> Platform:
        return replace(self, **changes)
