"""The structural load channels of a turbine run, from its records: the platform's
motion and accelerations, the rotor's hub loads and generator torque, through
:mod:`fowtsim.structure.loads` (computed once after the run: no cost in the time loop)."""

from __future__ import annotations

import numpy as np

from fowtsim.model.turbine import Turbine
from fowtsim.model.structure import PointMasses
from fowtsim.sim.state import (C_AERO_TORQUE, C_AZIMUTH, C_OMEGA, C_PITCH, C_ROOT_MXC1, C_TORQUE, HUB_COLUMNS,
                               STRUCTURAL_CHANNELS)
from fowtsim.structure.loads import (RotorLoadsSeries, blade_root_loads, platform_motion, rotation_matrices,
                                     structural_loads)


def blade_masses(turbine: Turbine) -> PointMasses:
    """One blade's mass distribution as point masses in its coned frame (x_c, y_c, z_c from
    the root: on the pitch axis, z_c), one per strip between the mass stations, at the
    strip's centroid (the mass and first moment of the linear density exact)."""
    blade = turbine.rotor.blade
    if blade.mass_span.size < 2:
        return PointMasses.empty()
    s = blade.mass_span - blade.mass_span[0]
    m0, m1, h = blade.mass_density[:-1], blade.mass_density[1:], np.diff(s)
    dm = 0.5 * (m0 + m1) * h
    # each strip's mass at its centroid: the first moment of the linear density exactly
    total = np.where(m0 + m1 > 0, m0 + m1, 1.0)
    at = s[:-1] + h * (m0 + 2.0 * m1) / (3.0 * total)
    return PointMasses(dm, np.column_stack([np.zeros_like(at), np.zeros_like(at), at]), np.zeros((dm.size, 3, 3)))


def body_accelerations(y: np.ndarray, acc: np.ndarray) -> np.ndarray:
    """Platform accelerations (n, 6) in the platform's axes (translations) from the state
    y (n, >= 6) and the accelerations ``acc`` (n, 6) in inertial axes."""
    rot = rotation_matrices(y[:, 3:6])
    out = np.array(acc, dtype=float, copy=True)
    out[:, :3] = np.einsum("nji,nj->ni", rot, acc[:, :3])
    return out


def structural_channels(turbine: Turbine, q: np.ndarray, v: np.ndarray, a: np.ndarray, rotor_record: np.ndarray,
                        scale: np.ndarray, shaft_body: np.ndarray, apex_body: np.ndarray) -> dict:
    """Dataset variables of :data:`fowtsim.sim.state.STRUCTURAL_CHANNELS` for a run of
    ``turbine`` (which must carry its ``structure``)."""
    gear = turbine.drivetrain.gearbox_ratio
    rotor = RotorLoadsSeries(rotor_record[:, list(HUB_COLUMNS)], gear * rotor_record[:, C_TORQUE],
                             rotor_record[:, C_OMEGA], np.asarray(scale, float))
    motion = platform_motion(q, v, a)
    loads = structural_loads(turbine.structure, motion, rotor, shaft_body, apex_body)
    loads["RotThrust"] = loads["LSShftFxa"]
    # the blade roots: Eq. (9)'s rotor acceleration, each blade at its azimuth
    omega_dot = (rotor_record[:, C_AERO_TORQUE] - gear * rotor_record[:, C_TORQUE]) / turbine.rotor_inertia
    n_blades = turbine.rotor.n_blades
    masses = blade_masses(turbine)
    for b in range(3):
        if b < n_blades:
            azimuth = rotor_record[:, C_AZIMUTH] + 2.0 * np.pi * b / n_blades
            aero = rotor_record[:, C_ROOT_MXC1 + 2 * b: C_ROOT_MXC1 + 2 * b + 2]  # the blade's own, not ramped
            mx, my = blade_root_loads(masses, turbine.rotor.hub_radius, turbine.rotor.cone_angle, motion, azimuth,
                                      rotor_record[:, C_OMEGA], omega_dot, aero, shaft_body, apex_body)
        else:
            mx = my = np.full(q.shape[0], np.nan)
        loads[f"RootMxc{b + 1}"], loads[f"RootMyc{b + 1}"] = mx, my
    # the pitched frame: pitch to feather turns it by -beta about z_c (the leading edge into
    # the wind), so y_b = sin(beta) x_c + cos(beta) y_c
    beta = rotor_record[:, C_PITCH]
    loads["RootMyb1"] = np.sin(beta) * loads["RootMxc1"] + np.cos(beta) * loads["RootMyc1"]
    return {c.name: (("time",), loads[c.name] * c.scale, {"units": c.units, "long_name": c.long_name})
            for c in STRUCTURAL_CHANNELS}
