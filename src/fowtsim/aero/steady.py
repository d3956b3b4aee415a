"""Steady-state rotor performance: loads in steady wind, Cp/Ct/Cq surfaces over TSR and
pitch (paper Fig. 8), and rotor loads in a frame fixed to the tower.

Conventions: tip-speed ratio uses the blade tip distance from the apex,
``TSR = Omega R_tip / V`` (as ROSCO's DISCON ``WE_BladeRadius`` and its Cp tables);
the coefficients use the swept area of the coned disk, ``pi (R_tip cos(cone))^2``, as
CCBlade and OpenFAST do.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import xarray as xr

from fowtsim.aero.rotor import HUB_FX, HUB_MX, BemtState, RotorDisk, disk_loads


def shaft_to_inertial(shaft_tilt: float) -> np.ndarray:
    """Rotation matrix from the shaft frame to the inertial frame for a fixed tower.

    A nose-up tilt (positive) is a rotation about +y, so the shaft axis points
    downwind and slightly down.
    """
    c, s = np.cos(shaft_tilt), np.sin(shaft_tilt)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def steady_inflow(disk: RotorDisk, wind_speed: float, shear_exponent: float = 0.0) -> np.ndarray:
    """Sector inflow in the shaft frame for a steady wind along +x with power-law shear.

    ``wind_speed`` is the speed at hub (apex) height; the profile is
    ``V(z) = wind_speed * (z / z_hub) ** shear_exponent``.
    """
    rotor = disk.rotor
    rot = shaft_to_inertial(rotor.shaft_tilt)
    pos = disk.sector_positions() @ rot.T
    z = rotor.hub_height + pos[..., 2]
    speed = wind_speed * np.power(np.maximum(z, 1e-3) / rotor.hub_height, shear_exponent)
    wind_inertial = np.zeros(pos.shape)
    wind_inertial[..., 0] = speed
    return wind_inertial @ rot


@dataclass(frozen=True)
class RotorLoads:
    """Steady rotor loads: thrust along the shaft [N], aerodynamic torque [N m], power [W]."""

    thrust: float
    torque: float
    power: float
    hub: np.ndarray


class SteadyRotor:
    """Evaluates a rotor in steady wind, warm-starting each solve from the previous one.

    Parameters
    ----------
    disk : RotorDisk
    shear_exponent : float
        Power-law exponent of the steady wind profile (0: uniform).
    """

    def __init__(self, disk: RotorDisk, shear_exponent: float = 0.0):
        self.disk = disk
        self.shear_exponent = float(shear_exponent)
        self.state = BemtState.empty(disk)
        self.n_solves = 0
        self._unit_inflow = steady_inflow(disk, 1.0, shear_exponent)

    @property
    def rotor(self):
        return self.disk.rotor

    def loads(self, wind_speed: float, rotor_speed: float, pitch: float) -> RotorLoads:
        """Loads at wind speed [m/s], rotor speed [rad/s] and collective pitch [rad]."""
        hub = disk_loads(self.disk, wind_speed * self._unit_inflow, rotor_speed, pitch, self.state)
        self.n_solves += 1
        return RotorLoads(thrust=float(hub[HUB_FX]), torque=float(hub[HUB_MX]),
                          power=float(hub[HUB_MX] * rotor_speed), hub=hub)

    def coefficients(self, tsr: float, pitch: float, wind_speed: float = 10.0) -> tuple[float, float, float]:
        """(Cp, Ct, Cq) at tip-speed ratio ``tsr`` and pitch [rad]."""
        rotor = self.rotor
        omega = tsr * wind_speed / rotor.tip_radius
        ld = self.loads(wind_speed, omega, pitch)
        q = 0.5 * rotor.air_density * wind_speed**2 * rotor.swept_area
        return ld.power / (q * wind_speed), ld.thrust / q, ld.torque / (q * rotor.swept_radius)


def performance_surfaces(disk: RotorDisk, tsr: np.ndarray, pitch_deg: np.ndarray,
                         wind_speed: float = 10.0, shear_exponent: float = 0.0) -> xr.Dataset:
    """Cp, Ct, Cq over tip-speed ratio x pitch (paper Fig. 8), as an xarray Dataset."""
    tsr = np.asarray(tsr, float)
    pitch_deg = np.asarray(pitch_deg, float)
    steady = SteadyRotor(disk, shear_exponent)
    cp = np.empty((tsr.size, pitch_deg.size))
    ct = np.empty_like(cp)
    cq = np.empty_like(cp)
    for j, p in enumerate(pitch_deg):
        for i, t in enumerate(tsr):
            cp[i, j], ct[i, j], cq[i, j] = steady.coefficients(t, np.deg2rad(p), wind_speed)
    rotor = disk.rotor
    coords = {"tsr": ("tsr", tsr, {"long_name": "tip-speed ratio", "units": "-"}),
              "pitch": ("pitch", pitch_deg, {"long_name": "blade pitch", "units": "deg"})}
    attrs = {"wind_speed": wind_speed, "shear_exponent": shear_exponent,
             "n_radial": disk.n_radial, "n_azimuth": disk.n_azimuth,
             "tip_radius": rotor.tip_radius, "swept_area": rotor.swept_area,
             "air_density": rotor.air_density}
    return xr.Dataset(
        {"cp": (("tsr", "pitch"), cp, {"long_name": "power coefficient", "units": "-"}),
         "ct": (("tsr", "pitch"), ct, {"long_name": "thrust coefficient", "units": "-"}),
         "cq": (("tsr", "pitch"), cq, {"long_name": "torque coefficient", "units": "-"})},
        coords=coords, attrs=attrs)
