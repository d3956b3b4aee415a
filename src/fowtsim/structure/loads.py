"""Structural loads of the rigid tower, nacelle and rotor from the platform's motion and
the rotor's loads (beyond the paper; ElastoDyn's load channels with its tower and blade
degrees of freedom off).

Everything above a cut (the tower base, the yaw bearing, the low-speed shaft) is a set
of rigid point masses moving with the platform. With the platform's pose (R, the
reference point), angular velocity w and acceleration alpha, and the reference point's
acceleration a_0, a mass at r = R b (from the reference point) accelerates at

    a = a_0 + alpha x r + w x (w x r),

and the part above the cut, with external loads (F_e, M_e about the cut point c), puts on
the part below (ElastoDyn's sign: a downwind thrust gives a positive TwrBsMyt)

    F = F_e + sum m (g - a)
    M = M_e + sum (r - r_c) x m (g - a) - sum (I alpha + w x I w) - J Omega (w x e_s)

(Newton and Euler for the part above; the last term is the gyroscopic moment of the
turning rotor, J its angular momentum per rotor speed about the shaft e_s). The rotor's
external loads are its aerodynamic hub loads with, about the shaft, the generator's
reaction instead of the aerodynamic torque (the difference accelerates the rotor, Eq. 9).
Loads are written in the platform's axes (ElastoDyn's tower-base t and yaw-bearing p
frames for a rigid tower and zero yaw), forces in N, moments in N m.
"""

from __future__ import annotations

from typing import NamedTuple

import numpy as np

from fowtsim.model.structure import PointMasses, TurbineStructure

GRAVITY = 9.80665


class Motion(NamedTuple):
    """The platform's motion over a run, each (n, 3) in inertial axes unless said."""

    rotation: np.ndarray       # (n, 3, 3) platform frame in inertial axes
    origin: np.ndarray         # (n, 3) reference point position [m]
    angular_velocity: np.ndarray      # (n, 3) [rad/s]
    angular_acceleration: np.ndarray  # (n, 3) [rad/s^2]
    acceleration: np.ndarray          # (n, 3) of the reference point [m/s^2]


def rotation_matrices(angles: np.ndarray) -> np.ndarray:
    """R = Rz(yaw) Ry(pitch) Rx(roll) for (n, 3) angles (fowtsim's platform rotation)."""
    roll, pitch, yaw = angles[:, 0], angles[:, 1], angles[:, 2]
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    r = np.empty((angles.shape[0], 3, 3))
    r[:, 0, 0] = cy * cp
    r[:, 0, 1] = cy * sp * sr - sy * cr
    r[:, 0, 2] = cy * sp * cr + sy * sr
    r[:, 1, 0] = sy * cp
    r[:, 1, 1] = sy * sp * sr + cy * cr
    r[:, 1, 2] = sy * sp * cr - cy * sr
    r[:, 2, 0] = -sp
    r[:, 2, 1] = cp * sr
    r[:, 2, 2] = cp * cr
    return r


def platform_motion(q: np.ndarray, v: np.ndarray, a: np.ndarray) -> Motion:
    """:class:`Motion` from the platform state q, its rates v and accelerations a, each
    (n, 6) (surge, sway, heave [m], roll, pitch, yaw [rad]; the rates of the rotations are
    the angular velocity, as the equations of motion take them)."""
    return Motion(rotation_matrices(q[:, 3:6]), q[:, :3], v[:, 3:6], a[:, 3:6], a[:, :3])


def point_accelerations(motion: Motion, points_body: np.ndarray) -> np.ndarray:
    """Accelerations (n, k, 3) of body points (k, 3) (from the reference point)."""
    r = np.einsum("nij,kj->nki", motion.rotation, points_body)
    w = motion.angular_velocity[:, None, :]
    return (motion.acceleration[:, None, :] + np.cross(motion.angular_acceleration[:, None, :], r)
            + np.cross(w, np.cross(w, r)))


def cut_loads(motion: Motion, masses: PointMasses, cut_body: np.ndarray, force: np.ndarray, moment: np.ndarray,
              spin: np.ndarray | None = None, gravity: float = GRAVITY) -> tuple[np.ndarray, np.ndarray]:
    """Loads (force, moment about the cut point), each (n, 3) in the platform's axes, that
    the rigid ``masses`` above a cut at ``cut_body`` (platform frame) put on the part
    below, with external ``force`` and ``moment`` (about the cut point) on them, (n, 3)
    inertial. ``spin``: (n, 3) angular momentum of turning parts [kg m^2/s], inertial."""
    rot = motion.rotation
    r = np.einsum("nij,kj->nki", rot, masses.position)
    r_c = np.einsum("nij,j->ni", rot, cut_body)
    acc = point_accelerations(motion, masses.position)
    g = np.array([0.0, 0.0, -gravity])
    weighed = masses.mass[None, :, None] * (g[None, None, :] - acc)  # m (g - a), (n, k, 3)
    f = force + weighed.sum(axis=1)
    m = moment + np.cross(r - r_c[:, None, :], weighed).sum(axis=1)
    inertia = np.einsum("nij,kjl,nml->nkim", rot, masses.inertia, rot)  # R I R^T per mass
    w, alpha = motion.angular_velocity, motion.angular_acceleration
    iw = np.einsum("nkij,nj->nki", inertia, w)
    m -= np.einsum("nkij,nj->ni", inertia, alpha) + np.cross(w[:, None, :], iw).sum(axis=1)
    if spin is not None:
        m -= np.cross(w, spin)
    to_body = np.transpose(rot, (0, 2, 1))
    return np.einsum("nij,nj->ni", to_body, f), np.einsum("nij,nj->ni", to_body, m)


class RotorLoadsSeries(NamedTuple):
    """The rotor's loads over a run."""

    hub: np.ndarray              # (n, 6) aerodynamic Fx, Fy, Fz, Mx, My, Mz at the apex, shaft frame [N, N m]
    generator_reaction: np.ndarray  # (n,) gear ratio x generator torque [N m]
    rotor_speed: np.ndarray      # (n,) [rad/s]
    scale: np.ndarray            # (n,) factor on the rotor's loads (a thrust ramp; 1 otherwise)


def structural_loads(structure: TurbineStructure, motion: Motion, rotor: RotorLoadsSeries,
                     shaft_body: np.ndarray, apex_body: np.ndarray, gravity: float = GRAVITY) -> dict[str, np.ndarray]:
    """The tower-base (``TwrBs*t``), yaw-bearing (``YawBr*p``) and low-speed-shaft
    (``LSShftFxa``) loads [N, N m], the rotor's aerodynamic loads in those frames and the
    nacelle accelerometer's acceleration along the shaft (``NcIMUTAxs`` [m/s^2]) of a run.

    ``shaft_body`` (3, 3): the shaft frame in the platform frame (columns: downwind shaft
    axis, lateral, up); ``apex_body`` (3,): the rotor apex in the platform frame [m]."""
    rot = motion.rotation
    shaft = np.einsum("nij,jk->nik", rot, shaft_body)  # shaft frame in inertial axes
    hub = rotor.hub * rotor.scale[:, None]
    # the rotor's loads on the nacelle at the apex: aerodynamic forces and out-of-plane
    # moments, and about the shaft the generator's reaction
    f_shaft = hub[:, :3]
    m_shaft = np.column_stack([rotor.generator_reaction * rotor.scale, hub[:, 4], hub[:, 5]])
    f_rotor = np.einsum("nij,nj->ni", shaft, f_shaft)
    m_rotor = np.einsum("nij,nj->ni", shaft, m_shaft)
    apex = np.einsum("nij,j->ni", rot, apex_body)
    e_s = shaft[:, :, 0]
    spin = structure.spin_inertia * rotor.rotor_speed[:, None] * e_s
    out = {}
    for prefix, suffix, masses, height in (("TwrBs", "t", structure.above_tower_base, structure.tower_base_height),
                                           ("YawBr", "p", structure.above_yaw_bearing, structure.tower_top_height)):
        cut = np.array([0.0, 0.0, height])
        r_c = np.einsum("nij,j->ni", rot, cut)
        moment = m_rotor + np.cross(apex - r_c, f_rotor)
        f, m = cut_loads(motion, masses, cut, f_rotor, moment, spin, gravity)
        for k, axis in enumerate("xyz"):
            out[f"{prefix}F{axis}{suffix}"] = f[:, k]
            out[f"{prefix}M{axis}{suffix}"] = m[:, k]
    # the shaft: the rotor (hub and blades) on the nacelle, along the shaft axis
    rotor_acc = point_accelerations(motion, structure.rotor.position)
    g = np.array([0.0, 0.0, -gravity])
    shaft_force = f_rotor + (structure.rotor.mass[None, :, None] * (g - rotor_acc)).sum(axis=1)
    out["LSShftFxa"] = np.einsum("ni,ni->n", shaft_force, e_s)
    imu_acc = point_accelerations(motion, structure.imu_position[None, :])[:, 0, :]
    out["NcIMUTAxs"] = np.einsum("ni,ni->n", imu_acc, e_s)
    return out
