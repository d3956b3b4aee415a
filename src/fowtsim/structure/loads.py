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
frames for a rigid tower and zero yaw), forces in N, moments in N m. The sums over the
masses are done once, as the mass, first moment and inertia tensor about each cut
(:func:`mass_properties`), so a run's loads cost a few vector operations per step.
"""

from __future__ import annotations

import math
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


class MassProperties(NamedTuple):
    """A rigid set of point masses reduced about a cut point (platform frame)."""

    mass: float                 # [kg]
    first_moment: np.ndarray    # (3,) sum m (b - c) [kg m]
    inertia: np.ndarray         # (3, 3) about the cut point, own inertias included [kg m^2]
    cut: np.ndarray             # (3,) the cut point c [m]


def mass_properties(masses: PointMasses, cut_body: np.ndarray) -> MassProperties:
    """Mass, first moment and inertia tensor about ``cut_body`` of ``masses``."""
    d = masses.position - cut_body
    point = np.einsum("k,kij->ij", masses.mass, np.einsum("ki,ki->k", d, d)[:, None, None] * np.eye(3)
                      - np.einsum("ki,kj->kij", d, d))
    return MassProperties(masses.total, masses.mass @ d, point + masses.inertia.sum(axis=0),
                          np.asarray(cut_body, float))


class BodyMotion(NamedTuple):
    """The platform's motion in its own axes, each (n, 3)."""

    gravity: np.ndarray               # g in platform axes [m/s^2]
    acceleration: np.ndarray          # of the reference point [m/s^2]
    angular_velocity: np.ndarray      # [rad/s]
    angular_acceleration: np.ndarray  # [rad/s^2]


def body_motion(motion: Motion, gravity: float = GRAVITY) -> BodyMotion:
    """:class:`Motion` in the platform's axes (R^T of each vector)."""
    to_body = lambda x: np.einsum("nji,nj->ni", motion.rotation, x)  # noqa: E731
    g = np.broadcast_to(np.array([0.0, 0.0, -gravity]), motion.acceleration.shape)
    return BodyMotion(to_body(g), to_body(motion.acceleration), to_body(motion.angular_velocity),
                      to_body(motion.angular_acceleration))


def point_acceleration(motion: BodyMotion, point_body: np.ndarray) -> np.ndarray:
    """Acceleration (n, 3), platform axes, of the body point ``point_body`` (from the
    reference point): a_0 + alpha x b + w x (w x b)."""
    w = motion.angular_velocity
    b = np.broadcast_to(point_body, w.shape)
    return motion.acceleration + np.cross(motion.angular_acceleration, b) + np.cross(w, np.cross(w, b))


def cut_loads(motion: BodyMotion, body: MassProperties, force: np.ndarray, moment: np.ndarray,
              spin: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Loads (force, moment about the cut point), each (n, 3) in platform axes, that the
    rigid ``body`` above a cut puts on the part below, with external ``force`` and
    ``moment`` (about the cut point, platform axes) on it:

        F = F_e + m (g - a_c) - alpha x S - w x (w x S)
        M = M_e + S x (g - a_c) - I_c alpha - w x (I_c w) - w x h

    (S the first moment and I_c the inertia about the cut point c, a_c the cut point's
    acceleration, h the turning parts' angular momentum ``spin``): Newton and Euler for
    the rigid body, sum m (g - a_i) and sum d_i x m (g - a_i) over its point masses."""
    w, alpha = motion.angular_velocity, motion.angular_acceleration
    s = np.broadcast_to(body.first_moment, w.shape)
    relative = motion.gravity - point_acceleration(motion, body.cut)
    f = force + body.mass * relative - np.cross(alpha, s) - np.cross(w, np.cross(w, s))
    iw = w @ body.inertia.T
    m = moment + np.cross(s, relative) - alpha @ body.inertia.T - np.cross(w, iw)
    if spin is not None:
        m = m - np.cross(w, spin)
    return f, m


class RotorLoadsSeries(NamedTuple):
    """The rotor's loads over a run."""

    hub: np.ndarray              # (n, 6) aerodynamic Fx, Fy, Fz, Mx, My, Mz at the apex, shaft frame [N, N m]
    generator_reaction: np.ndarray  # (n,) gear ratio x generator torque [N m]
    rotor_speed: np.ndarray      # (n,) [rad/s]
    scale: np.ndarray            # (n,) factor on the rotor's loads (a thrust ramp; 1 otherwise)


def structural_loads(structure: TurbineStructure, motion: Motion, rotor: RotorLoadsSeries,
                     shaft_body: np.ndarray, apex_body: np.ndarray, gravity: float = GRAVITY) -> dict[str, np.ndarray]:
    """The tower-base (``TwrBs*t``), yaw-bearing (``YawBr*p``) and low-speed-shaft
    (``LSShftFxa``) loads [N, N m] and the nacelle accelerometer's acceleration along the
    shaft (``NcIMUTAxs`` [m/s^2]) of a run.

    ``shaft_body`` (3, 3): the shaft frame in the platform frame (columns: downwind shaft
    axis, lateral, up); ``apex_body`` (3,): the rotor apex in the platform frame [m]."""
    body = body_motion(motion, gravity)
    hub = rotor.hub * rotor.scale[:, None]
    # the rotor's loads on the nacelle at the apex: aerodynamic forces and out-of-plane
    # moments, and about the shaft the generator's reaction (platform axes)
    m_shaft = np.column_stack([rotor.generator_reaction * rotor.scale, hub[:, 4], hub[:, 5]])
    f_rotor = hub[:, :3] @ shaft_body.T
    m_rotor = m_shaft @ shaft_body.T
    e_s = shaft_body[:, 0]
    spin = structure.spin_inertia * rotor.rotor_speed[:, None] * e_s
    out = {}
    for prefix, suffix, masses, height in (("TwrBs", "t", structure.above_tower_base, structure.tower_base_height),
                                           ("YawBr", "p", structure.above_yaw_bearing, structure.tower_top_height)):
        cut = np.array([0.0, 0.0, height])
        moment = m_rotor + np.cross(apex_body - cut, f_rotor)
        f, m = cut_loads(body, mass_properties(masses, cut), f_rotor, moment, spin)
        for k, axis in enumerate("xyz"):
            out[f"{prefix}F{axis}{suffix}"] = f[:, k]
            out[f"{prefix}M{axis}{suffix}"] = m[:, k]
    # the shaft: the rotor (hub and blades) on the nacelle, along the shaft axis
    rotor_body = mass_properties(structure.rotor, structure.rotor.centre)
    shaft_force = f_rotor + rotor_body.mass * (body.gravity - point_acceleration(body, structure.rotor.centre))
    out["LSShftFxa"] = shaft_force @ e_s
    out["NcIMUTAxs"] = point_acceleration(body, structure.imu_position) @ e_s
    return out


def blade_frames(shaft_body: np.ndarray, cone: float, azimuth: np.ndarray) -> np.ndarray:
    """(n, 3, 3) coned blade frames (ElastoDyn's x_c, y_c, z_c) in the platform frame, as
    columns: the coned surface's normal e_n, against the blade's motion -e_t, and the coned
    pitch axis e_s (right-handed) of a blade at ``azimuth`` (n,) [rad] from the upward
    position."""
    c, s = np.cos(azimuth), np.sin(azimuth)
    zero = np.zeros_like(azimuth)
    e_r = np.stack([zero, -s, c], axis=1)
    e_t = np.stack([zero, -c, -s], axis=1)   # e_x x e_r
    e_x = np.stack([np.ones_like(azimuth), zero, zero], axis=1)
    cg, sg = math.cos(cone), math.sin(cone)
    e_n = cg * e_x + sg * e_r
    e_s = cg * e_r - sg * e_x
    shaft_frame = np.stack([e_n, -e_t, e_s], axis=2)  # (n, 3, 3) in shaft axes
    return np.einsum("ij,njk->nik", shaft_body, shaft_frame)


def blade_root_loads(blade: PointMasses, hub_radius: float, cone: float, motion: Motion, azimuth: np.ndarray,
                     rotor_speed: np.ndarray, rotor_acceleration: np.ndarray, aero_root: np.ndarray,
                     shaft_body: np.ndarray, apex_body: np.ndarray,
                     gravity: float = GRAVITY) -> tuple[np.ndarray, np.ndarray]:
    """In-plane and out-of-plane root moments (ElastoDyn's RootMxc, RootMyc) [N m], each
    (n,), of a rigid blade at ``azimuth``: its aerodynamic ones ``aero_root`` (n, 2) and
    the gravity and inertia of its mass ``blade`` (positions in the coned blade frame
    x_c, y_c, z_c from the root), the blade turning with the rotor
    (Omega, Omega') on the moving platform.

    The blade is a rigid body whose angular velocity is w + Omega e_s and angular
    acceleration alpha + Omega' e_s + w x Omega e_s (e_s the shaft axis); its root, at the
    hub radius on the coned pitch axis, accelerates with the apex plus the rotation about
    it; the loads follow from :func:`cut_loads` in the blade's axes."""
    rot = motion.rotation
    frames_body = blade_frames(shaft_body, cone, azimuth)            # blade axes in the platform frame
    frames = np.einsum("nij,njk->nik", rot, frames_body)             # ... in inertial axes
    to_blade = lambda x: np.einsum("nji,nj->ni", frames, x)  # noqa: E731
    e_shaft = np.einsum("nij,j->ni", rot, shaft_body[:, 0])
    w_p, a_p = motion.angular_velocity, motion.angular_acceleration
    w_b = w_p + rotor_speed[:, None] * e_shaft
    alpha_b = a_p + rotor_acceleration[:, None] * e_shaft + np.cross(w_p, rotor_speed[:, None] * e_shaft)
    apex = np.einsum("nij,j->ni", rot, apex_body)
    a_apex = motion.acceleration + np.cross(a_p, apex) + np.cross(w_p, np.cross(w_p, apex))
    rho = hub_radius * frames[:, :, 2]                               # apex -> root, inertial
    a_root = a_apex + np.cross(alpha_b, rho) + np.cross(w_b, np.cross(w_b, rho))
    g = np.broadcast_to(np.array([0.0, 0.0, -gravity]), a_root.shape)
    body = BodyMotion(to_blade(g), to_blade(a_root), to_blade(w_b), to_blade(alpha_b))
    props = mass_properties(blade, np.zeros(3))
    n = azimuth.size
    # aerodynamic: about x_c the in-plane moment, about y_c the out-of-plane one
    moment = np.column_stack([aero_root[:, 0], aero_root[:, 1], np.zeros(n)])
    _, m = cut_loads(body, props, np.zeros((n, 3)), moment)
    return m[:, 0], m[:, 1]
