"""The rotor in the time loop: the pose of the disk sectors from the platform state, the
wind at the moving sectors and the relative inflow, the BEMT over the disk (paper
Section 2.2, Eqs. 3-8), and the rotor loads carried to the platform reference point.

Shared by the bottom-fixed turbine (sectors at rest) and the floating turbine (sectors
moving with the platform), so both solve exactly the same aerodynamics.

Kinematics (rigid tower and blades, the paper's assumption): a sector point at body
position b moves to x = xi_t + R b with velocity xi_t' + w x (R b), R = Rz Ry Rx of the
platform angles and w the platform rotation rates (the linear rigid body of Eq. 1, as in
the hydrodynamics). The BEMT sees the wind minus that velocity (the platform-induced
velocities V_a, V_t of Eq. 3), in the shaft frame R R_tilt.
"""

from __future__ import annotations

import numpy as np

from fowtsim._numerics import njit, rotation_xyz
from fowtsim._numerics.wrench import add_force
from fowtsim.aero.rotor import disk_loads_kernel
from fowtsim.wind.field import sample_field

WIND_SIGNALS = ("hub", "rotor_average")

# the rotor's output channels, in the column order both time loops record them
ROTOR_CHANNELS = (  # name, units, long name, scale from SI
    ("RotSpeed", "rpm", "rotor speed", 30.0 / np.pi),
    ("BldPitch1", "deg", "blade pitch", 180.0 / np.pi),
    ("GenTq", "kN m", "generator torque", 1e-3),
    ("GenPwr", "kW", "generator power", 1e-3),
    ("RotThrust", "kN", "rotor thrust (along the shaft)", 1e-3),
    ("RotTorq", "kN m", "aerodynamic rotor torque", 1e-3),
    ("Wind1VelX", "m/s", "hub-height wind (HHwind)", 1.0),
    ("RAwind", "m/s", "rotor-disk-averaged wind (Eq. 33)", 1.0),
    ("WindOp", "m/s", "operating-point wind of the controller", 1.0),
)


def check_wind_signal(signal: str) -> None:
    if signal not in WIND_SIGNALS:
        raise ValueError(f"wind signal must be one of {WIND_SIGNALS}, got {signal!r}")


@njit
def rotor_aero_step(t, omega, pitch, wind_u, y0, inv_dy, z0, inv_dz, inv_dt, speed, periodic, sector_xyz,
                    sector_vel, hub_xyz, rot, area_w, r, dr, chord, twist, sigma_p, c_tip, c_hub, e_n, e_t,
                    e_s, n_blades, rho, cl, cd, alpha0, inv_dalpha, phi_state, slope_state, warm, sectors,
                    work, wind_in, offsets, weights, hub_wind, hub_off, hub_w, wind_shaft, hub):
    """Wind at the sectors and the hub at time t, the relative inflow in the shaft frame
    ``rot`` (shaft to inertial), then the BEMT at (omega, pitch).

    ``sector_xyz``, ``sector_vel`` (3, N_r N_theta) and ``hub_xyz`` (3, 1) are inertial
    positions and velocities by axis. Writes the hub loads ``hub`` (6,) (shaft frame,
    about the apex) and returns (hub-point u, disk-averaged u of Eq. 33), both of the
    free wind, not relative to the moving rotor.
    """
    n_r, n_t = phi_state.shape
    sample_field(wind_u, y0, inv_dy, z0, inv_dz, inv_dt, speed, periodic, t, sector_xyz, wind_in, offsets, weights)
    sample_field(wind_u, y0, inv_dy, z0, inv_dz, inv_dt, speed, periodic, t, hub_xyz, hub_wind, hub_off, hub_w)
    ra = 0.0
    p = 0
    for i in range(n_r):
        for j in range(n_t):
            ra += area_w[p] * wind_in[p, 0]
            wx = wind_in[p, 0] - sector_vel[0, p]
            wy = wind_in[p, 1] - sector_vel[1, p]
            wz = wind_in[p, 2] - sector_vel[2, p]
            for k in range(3):
                wind_shaft[i, j, k] = rot[0, k] * wx + rot[1, k] * wy + rot[2, k] * wz
            p += 1
    disk_loads_kernel(wind_shaft, omega, pitch, r, dr, chord, twist, sigma_p, c_tip, c_hub, e_n, e_t, e_s,
                      n_blades, rho, cl, cd, alpha0, inv_dalpha, phi_state, slope_state, warm, sectors, work, hub)
    return hub_wind[0, 0], ra


@njit
def rotor_pose(q, v, body_points, apex_body, shaft_body, platform_rot, sector_xyz, sector_vel, hub_xyz,
               hub_vel, rot):
    """Sector and hub positions and velocities for platform pose q and rates v.

    ``body_points`` (3, n) are the sector points and ``apex_body`` (3,) the rotor apex
    relative to the reference point with the platform at rest; ``shaft_body`` (3, 3) is
    the shaft frame in the platform frame (the tilt). Writes ``sector_xyz``,
    ``sector_vel`` (3, n), ``hub_xyz`` (3, 1), ``hub_vel`` (3,) and ``rot`` = R R_tilt,
    the shaft frame in inertial axes; ``platform_rot`` (3, 3) is work space.
    """
    rotation_xyz(q[3], q[4], q[5], platform_rot)
    R = platform_rot
    wx, wy, wz = v[3], v[4], v[5]
    for p in range(body_points.shape[1]):
        bx, by, bz = body_points[0, p], body_points[1, p], body_points[2, p]
        rx = R[0, 0] * bx + R[0, 1] * by + R[0, 2] * bz
        ry = R[1, 0] * bx + R[1, 1] * by + R[1, 2] * bz
        rz = R[2, 0] * bx + R[2, 1] * by + R[2, 2] * bz
        sector_xyz[0, p] = q[0] + rx
        sector_xyz[1, p] = q[1] + ry
        sector_xyz[2, p] = q[2] + rz
        sector_vel[0, p] = v[0] + wy * rz - wz * ry
        sector_vel[1, p] = v[1] + wz * rx - wx * rz
        sector_vel[2, p] = v[2] + wx * ry - wy * rx
    bx, by, bz = apex_body[0], apex_body[1], apex_body[2]
    rx = R[0, 0] * bx + R[0, 1] * by + R[0, 2] * bz
    ry = R[1, 0] * bx + R[1, 1] * by + R[1, 2] * bz
    rz = R[2, 0] * bx + R[2, 1] * by + R[2, 2] * bz
    hub_xyz[0, 0] = q[0] + rx
    hub_xyz[1, 0] = q[1] + ry
    hub_xyz[2, 0] = q[2] + rz
    hub_vel[0] = v[0] + wy * rz - wz * ry
    hub_vel[1] = v[1] + wz * rx - wx * rz
    hub_vel[2] = v[2] + wx * ry - wy * rx
    for i in range(3):
        for j in range(3):
            rot[i, j] = R[i, 0] * shaft_body[0, j] + R[i, 1] * shaft_body[1, j] + R[i, 2] * shaft_body[2, j]


@njit
def rotor_platform_loads(hub, reaction_torque, rot, hub_xyz, q, scale, out):
    """The rotor's loads on the platform, about its reference point in inertial axes,
    times ``scale``; written into ``out`` (6,).

    The aerodynamic forces and the out-of-plane moments pass to the nacelle whole; about
    the shaft only the generator's reaction (gear ratio times generator torque) does: the
    rest of the aerodynamic torque accelerates the rotor (Eq. 9).
    """
    fx = scale * (rot[0, 0] * hub[0] + rot[0, 1] * hub[1] + rot[0, 2] * hub[2])
    fy = scale * (rot[1, 0] * hub[0] + rot[1, 1] * hub[1] + rot[1, 2] * hub[2])
    fz = scale * (rot[2, 0] * hub[0] + rot[2, 1] * hub[1] + rot[2, 2] * hub[2])
    mx, my, mz = reaction_torque, hub[4], hub[5]
    for i in range(3):
        out[3 + i] = scale * (rot[i, 0] * mx + rot[i, 1] * my + rot[i, 2] * mz)
    out[0] = 0.0
    out[1] = 0.0
    out[2] = 0.0
    add_force(out, hub_xyz[0, 0] - q[0], hub_xyz[1, 0] - q[1], hub_xyz[2, 0] - q[2], fx, fy, fz)


def body_sector_points(sector_positions: np.ndarray, shaft_body: np.ndarray, apex_body: np.ndarray) -> np.ndarray:
    """Sector points (3, N_r N_theta) in the platform frame from their shaft-frame
    positions relative to the apex (N_r, N_theta, 3)."""
    pts = sector_positions.reshape(-1, 3) @ shaft_body.T + apex_body
    return np.ascontiguousarray(pts.T)


def disk_area_weights(r: np.ndarray, dr: float, n_azimuth: int) -> np.ndarray:
    """Weights r_i dr dtheta / S of Eq. (33) over the sectors (radius along the blade)."""
    w = np.outer(r * dr, np.full(n_azimuth, 2 * np.pi / n_azimuth))
    return (w / w.sum()).ravel()
