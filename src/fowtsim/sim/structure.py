"""The structural load channels of a turbine run, from its records: the platform's
motion and accelerations, the rotor's hub loads and generator torque, through
:mod:`fowtsim.structure.loads` (computed once after the run: no cost in the time loop)."""

from __future__ import annotations

import numpy as np

from fowtsim.model.turbine import Turbine
from fowtsim.sim.state import C_OMEGA, C_TORQUE, HUB_COLUMNS, STRUCTURAL_CHANNELS
from fowtsim.structure.loads import RotorLoadsSeries, platform_motion, rotation_matrices, structural_loads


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
    loads = structural_loads(turbine.structure, platform_motion(q, v, a), rotor, shaft_body, apex_body)
    loads["RotThrust"] = loads["LSShftFxa"]
    return {c.name: (("time",), loads[c.name] * c.scale, {"units": c.units, "long_name": c.long_name})
            for c in STRUCTURAL_CHANNELS}
