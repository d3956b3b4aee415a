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

import math
from typing import NamedTuple

import numpy as np

from fowtsim._numerics import njit, rotation_xyz
from fowtsim._numerics.wrench import add_force
from fowtsim.errors import ModelError
from fowtsim.aero.dynamic_inflow import InflowState
from fowtsim.aero.rotor import (BemtMemory, BemtState, DiskArrays, RotorDisk, blade_root_aero, disk_loads_kernel,
                                load_sectors)
from fowtsim.aero.unsteady_airfoil import AirfoilState
from fowtsim.sim.state import (C_AERO_TORQUE, C_AZIMUTH, C_HH, C_HUB_FY, C_HUB_FZ, C_HUB_MY, C_HUB_MZ, C_OMEGA,
                               C_PITCH, C_POWER, C_RA, C_REL, C_ROOT_MXC1, C_TAU1, C_THRUST, C_TORQUE, C_XDOT)
from fowtsim.wind.field import SampleWork, WindField, WindGrid, sample_field, sample_work
from fowtsim.model.choices import WIND_SIGNALS


class RotorGeometry(NamedTuple):
    """The rotor in the platform frame with the platform at rest (constant over a run)."""

    body_points: np.ndarray   # (3, N_r N_theta) sector mid-points relative to the reference point [m]
    apex_body: np.ndarray     # (3,) rotor apex relative to the reference point [m]
    shaft_body: np.ndarray    # (3, 3) shaft frame in the platform frame (the tilt)
    area_weights: np.ndarray  # (N_r N_theta,) weights of Eq. (33), summing to 1


class RotorKinematics(NamedTuple):
    """Where the sectors are and how they move, in inertial axes (written by
    :func:`rotor_pose` every step; at rest for a bottom-fixed rotor)."""

    sector_xyz: np.ndarray    # (3, N_r N_theta) positions by axis [m]
    sector_vel: np.ndarray    # (3, N_r N_theta) velocities by axis [m/s]
    hub_xyz: np.ndarray       # (3, 1) apex position [m]
    hub_vel: np.ndarray       # (3,) apex velocity [m/s]
    rot: np.ndarray           # (3, 3) shaft frame in inertial axes
    platform_rot: np.ndarray  # (3, 3) work space: the platform rotation


class RotorWork(NamedTuple):
    """Work arrays of :func:`rotor_aero_step`; ``hub`` holds its result."""

    wind_in: np.ndarray       # (N_r N_theta, 3) free wind at the sectors [m/s]
    sector_sample: SampleWork
    hub_wind: np.ndarray      # (1, 3) free wind at the apex [m/s]
    hub_sample: SampleWork
    wind_shaft: np.ndarray    # (N_r, N_theta, 3) relative inflow in the shaft frame [m/s]
    hub: np.ndarray           # (6,) hub loads Fx, Fy, Fz, Mx, My, Mz, shaft frame, about the apex [N, N m]
    azimuth: np.ndarray       # (3,) rotor azimuth of blade 1 [rad], the time [s] and rotor speed [rad/s] it was set at
    root: np.ndarray          # (6,) aerodynamic root moments in-plane, out-of-plane of blades 1-3 [N m]
    # (2 + threads,) int64: a threaded turbine step's claims of stations, all and those from
    # the tip, then whether each thread's block of stations has its inflow
    # (fowtsim.sim.floating.stations_beside_held_loads)
    claims: np.ndarray


class RotorArrays(NamedTuple):
    """Everything the compiled rotor step reads and writes, built once per run by
    :func:`rotor_arrays`."""

    wind: WindGrid
    disk: DiskArrays
    memory: BemtMemory
    inflow: InflowState
    airfoil: AirfoilState
    geometry: RotorGeometry
    kinematics: RotorKinematics
    work: RotorWork


class Drivetrain(NamedTuple):
    inertia: float     # rotor inertia about the shaft, I_r of Eq. (9) [kg m^2]
    gear: float        # gearbox ratio N [-]
    efficiency: float  # generator efficiency [-]


def rotor_arrays(disk: RotorDisk, wind: WindField, shaft_body: np.ndarray, apex_body: np.ndarray) -> RotorArrays:
    """Fresh rotor arrays (BEMT memory cold, the rotor at rest at the reference pose) for a
    rotor whose shaft frame in the platform frame is ``shaft_body`` and whose apex is at
    ``apex_body`` from the reference point."""
    body_points = body_sector_points(disk.sector_positions(), shaft_body, apex_body)
    n_pts = body_points.shape[1]
    geometry = RotorGeometry(body_points, np.array(apex_body, float), np.array(shaft_body, float),
                             disk_area_weights(disk.r, disk.dr, disk.n_azimuth))
    kinematics = RotorKinematics(body_points.copy(), np.zeros_like(body_points),
                                 geometry.apex_body.reshape(3, 1).copy(), np.zeros(3), geometry.shaft_body.copy(),
                                 np.empty((3, 3)))
    work = RotorWork(np.empty((n_pts, 3)), sample_work(n_pts), np.empty((1, 3)), sample_work(1),
                     np.empty((disk.n_radial, disk.n_azimuth, 3)), np.zeros(6), np.zeros(3), np.full(6, np.nan),
                     np.zeros(2 + max(disk.threads, 1), np.int64))
    return RotorArrays(wind.grid(), disk.arrays(), BemtState.empty(disk).memory(), disk.inflow_state(),
                       disk.airfoil_state(), geometry, kinematics, work)


def check_wind_signal(signal: str) -> None:
    if signal not in WIND_SIGNALS:
        raise ModelError(f"wind signal must be one of {WIND_SIGNALS}, got {signal!r}")


@njit
def rotor_aero_step(t, omega, pitch, warm, rotor):
    """Wind at the sectors and the hub at time t, the relative inflow in the shaft frame,
    then the BEMT at (omega, pitch) (``warm``: from the previous solution).

    ``rotor`` is a :class:`RotorArrays` whose kinematics hold the sector and hub positions
    and velocities. Writes the hub loads ``rotor.work.hub`` (6,) (shaft frame, about the
    apex) and returns (hub-point u, disk-averaged u of Eq. 33), both of the free wind, not
    relative to the moving rotor.
    """
    hh, ra = rotor_inflow(t, rotor)
    disk_loads_kernel(t, rotor.work.wind_shaft, omega, pitch, rotor.disk, rotor.memory, rotor.inflow,
                      rotor.airfoil, warm, rotor.work.hub)
    rotor_after_loads(t, omega, warm, rotor)
    return hh, ra


@njit(inline="always")
def rotor_inflow(t, rotor):
    """The first part of :func:`rotor_aero_step`: the free wind at the sectors and the hub
    at time t and the relative inflow at the sectors in the shaft frame
    (``rotor.work.wind_shaft``); returns (hub-point u, disk-averaged u of Eq. 33)."""
    kin, work = rotor.kinematics, rotor.work
    wind_in, wind_shaft = work.wind_in, work.wind_shaft
    sample_field(rotor.wind, t, kin.sector_xyz, wind_in, work.sector_sample)
    for i in range(wind_shaft.shape[0]):
        _shaft_inflow(i, wind_in, kin.sector_vel, kin.rot, wind_shaft)
    return hub_wind_and_disk_average(t, rotor)


@njit(inline="always")
def _shaft_inflow(i, wind_in, sector_vel, rot, wind_shaft):
    # station i's relative inflow (free wind minus the sector's velocity) in the shaft frame
    n_t = wind_shaft.shape[1]
    for j in range(n_t):
        p = i * n_t + j
        wx = wind_in[p, 0] - sector_vel[0, p]
        wy = wind_in[p, 1] - sector_vel[1, p]
        wz = wind_in[p, 2] - sector_vel[2, p]
        for k in range(3):
            wind_shaft[i, j, k] = rot[0, k] * wx + rot[1, k] * wy + rot[2, k] * wz


@njit(inline="always")
def station_inflow(first, end, t, grid, sector_xyz, sector_vel, rot, wind_in, sample, wind_shaft):
    """:func:`rotor_inflow` for the sectors of stations ``first`` .. ``end - 1`` only (the
    points first N_theta .. end N_theta - 1, ``sample`` a :class:`SampleWork` for just
    those points): their free wind and relative inflow in the shaft frame, the same numbers
    point by point, for a threaded step that samples a block of stations, or one station,
    beside the solves."""
    n_t = wind_shaft.shape[1]
    sample_field(grid, t, sector_xyz[:, first * n_t:end * n_t], wind_in[first * n_t:end * n_t], sample)
    for i in range(first, end):
        _shaft_inflow(i, wind_in, sector_vel, rot, wind_shaft)


@njit(inline="always")
def hub_wind_and_disk_average(t, rotor):
    """The rest of :func:`rotor_inflow` once every station's free wind is in
    ``rotor.work.wind_in``: the wind at the hub, and (hub-point u, disk-averaged u)."""
    work = rotor.work
    sample_field(rotor.wind, t, rotor.kinematics.hub_xyz, work.hub_wind, work.hub_sample)
    return work.hub_wind[0, 0], disk_average(rotor.geometry.area_weights, work.wind_in)


@njit(inline="always")
def disk_average(area_w, wind_in):
    """Eq. (33): the area-weighted mean of the sectors' axial wind ``wind_in[:, 0]``, in four
    interleaved partial sums, then pairwise (one running sum over the 1800 points was a
    chain of dependent additions, 1.7 us a step; four overlap)."""
    n = area_w.shape[0]
    s0 = s1 = s2 = s3 = 0.0
    m = n - n % 4
    for p in range(0, m, 4):
        s0 += area_w[p] * wind_in[p, 0]
        s1 += area_w[p + 1] * wind_in[p + 1, 0]
        s2 += area_w[p + 2] * wind_in[p + 2, 0]
        s3 += area_w[p + 3] * wind_in[p + 3, 0]
    for p in range(m, n):
        s0 += area_w[p] * wind_in[p, 0]
    return (s0 + s1) + (s2 + s3)


@njit(inline="always")
def rotor_after_loads(t, omega, warm, rotor):
    """The last part of :func:`rotor_aero_step`, once the hub loads are summed: the rotor
    azimuth (trapezoidal in the rotor speed; restarted at 0 with a cold solve) and the
    blades' aerodynamic root moments there."""
    az = rotor.work.azimuth
    if not warm:
        az[0] = 0.0
        az[1] = t
        az[2] = omega
    elif t > az[1]:
        az[0] = (az[0] + 0.5 * (t - az[1]) * (omega + az[2])) % (2.0 * math.pi)
        az[1] = t
        az[2] = omega
    blade_root_aero(az[0], rotor.disk, load_sectors(rotor.memory, rotor.inflow, rotor.airfoil), rotor.work.root)


@njit
def record_rotor(k, omega, pitch, torque, efficiency, gear, work, hh, ra, xdot, tau1, rec):
    """Row k of the rotor record (:data:`fowtsim.sim.state.ROTOR_CHANNELS` columns, SI)
    from the rotor's work arrays ``work`` (:class:`RotorWork`: hub loads, azimuth, root
    moments); ``tau1`` the dynamic inflow's time constant (NaN when quasi-steady)."""
    hub = work.hub
    rec[k, C_OMEGA] = omega
    rec[k, C_PITCH] = pitch
    rec[k, C_TORQUE] = torque
    rec[k, C_POWER] = efficiency * torque * gear * omega
    rec[k, C_THRUST] = hub[0]
    rec[k, C_AERO_TORQUE] = hub[3]
    rec[k, C_HH] = hh
    rec[k, C_RA] = ra
    rec[k, C_XDOT] = xdot
    rec[k, C_REL] = hh - xdot
    rec[k, C_TAU1] = tau1
    rec[k, C_HUB_FY] = hub[1]
    rec[k, C_HUB_FZ] = hub[2]
    rec[k, C_HUB_MY] = hub[4]
    rec[k, C_HUB_MZ] = hub[5]
    rec[k, C_AZIMUTH] = work.azimuth[0]
    for i in range(6):
        rec[k, C_ROOT_MXC1 + i] = work.root[i]


@njit
def rotor_pose(q, v, geometry, kinematics):
    """Sector and hub positions and velocities for platform pose q and rates v.

    ``geometry`` (:class:`RotorGeometry`) is the rotor with the platform at rest; writes
    ``kinematics`` (:class:`RotorKinematics`): positions and velocities of the sectors and
    the apex, and ``rot`` = R R_tilt, the shaft frame in inertial axes.
    """
    rotor_frame(q, v, geometry, kinematics)
    pose_points(0, geometry.body_points.shape[1], q, v, geometry.body_points, kinematics.platform_rot,
                kinematics.sector_xyz, kinematics.sector_vel)


@njit(inline="always")
def rotor_frame(q, v, geometry, kinematics):
    """The part of :func:`rotor_pose` that is not per sector point: the platform rotation
    (``kinematics.platform_rot``), the apex's position and velocity and the shaft frame;
    a threaded step has each thread pose the points of its own block of stations
    (:func:`pose_points`) before the solves."""
    apex_body, shaft_body = geometry.apex_body, geometry.shaft_body
    hub_xyz, hub_vel, rot, platform_rot = (kinematics.hub_xyz, kinematics.hub_vel, kinematics.rot,
                                           kinematics.platform_rot)
    rotation_xyz(q[3], q[4], q[5], platform_rot)
    R = platform_rot
    wx, wy, wz = v[3], v[4], v[5]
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


@njit(inline="always")
def pose_points(p0, p1, q, v, body_points, R, sector_xyz, sector_vel):
    """Positions and velocities of sector points p0 .. p1 - 1 for pose q, rates v and the
    platform rotation R (:func:`rotor_frame`)."""
    wx, wy, wz = v[3], v[4], v[5]
    for p in range(p0, p1):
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
