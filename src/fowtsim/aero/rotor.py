"""The azimuthal rotor disk: N_r x N_theta annular sectors, each with its own inflow,
solved by the BEMT kernel and summed into hub loads (paper Section 2.2, Eqs. 5-6).

Frames
------
Shaft frame (x along the shaft pointing downwind, z up for zero tilt, y to port so that
the frame is right-handed). The rotor turns positively about +x (clockwise seen from
upwind). Azimuth psi is measured from the upward blade position in the direction of
rotation, so a blade at psi points along e_r = cos(psi) e_z - sin(psi) e_y and moves
along e_t = e_x x e_r. With precone gamma (tips upwind) a blade element at distance r
from the apex sits at r e_s, e_s = cos(gamma) e_r - sin(gamma) e_x; e_n = cos(gamma) e_x +
sin(gamma) e_r is the normal of the coned surface it sweeps.

Each sector carries 1/N_theta of the annulus: Eq. (5) dF_n = rho W^2 B c C_n dr / (2 N_theta)
and Eq. (6) dM = r dF_t. The sectors are fixed in space; the wind differs between them,
which gives the out-of-plane moments and in-plane forces of a non-uniform inflow.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import NamedTuple

import numpy as np

from fowtsim._numerics import njit
from fowtsim._numerics.wrench import add_force
from fowtsim.aero import bemt
from fowtsim.aero.polars import DEFAULT_ALPHA_STEP_DEG, PolarTable, StationPolars, tabulate_polars
from fowtsim.model.rotor import ModelError, Rotor

# hub loads in the shaft frame
HUB_FX, HUB_FY, HUB_FZ, HUB_MX, HUB_MY, HUB_MZ = range(6)


class DiskArrays(NamedTuple):
    """The disk as :func:`disk_loads_kernel` reads it (:meth:`RotorDisk.arrays`)."""

    r: np.ndarray         # (N_r,) sector mid-radius from the apex along the blade [m]
    dr: float             # radial width [m]
    chord: np.ndarray     # (N_r,) chord [m]
    twist: np.ndarray     # (N_r,) twist [rad]
    sigma_p: np.ndarray   # (N_r,) local solidity B c / (2 pi r) [-]
    c_tip: np.ndarray     # (N_r,) Prandtl tip-loss constants (inf: no loss)
    c_hub: np.ndarray     # (N_r,) hub-loss constants
    e_n: np.ndarray       # (N_theta, 3) normal of the coned surface, shaft frame
    e_t: np.ndarray       # (N_theta, 3) direction of blade motion
    e_s: np.ndarray       # (N_theta, 3) along the coned blade
    n_blades: float       # number of blades B
    rho: float            # air density [kg/m^3]
    cl: np.ndarray        # (N_r, n_alpha) lift per station on the uniform alpha grid
    cd: np.ndarray        # (N_r, n_alpha) drag per station
    alpha0: float         # first angle of the grid [rad]
    inv_dalpha: float     # inverse grid step [1/rad]


class BemtMemory(NamedTuple):
    """What the BEMT keeps between solves and its scratch (:meth:`BemtState.memory`)."""

    phi: np.ndarray       # (N_r, N_theta) previous inflow angles [rad], updated in place
    slope: np.ndarray     # (N_r, N_theta) residual slopes at those roots
    sectors: np.ndarray   # (N_r, N_theta, N_OUT) per-sector solutions (previous on entry)
    work: np.ndarray      # (N_theta, N_WORK + 2) scratch


@dataclass(frozen=True)
class RotorDisk:
    """The packed arrays of a rotor discretised into sectors (built once per case).

    Attributes
    ----------
    r : (N_r,) distance of the sector mid-radius from the apex along the blade [m]
        (``r_i = R_hub + (i - 0.5) dr`` as in Eq. 33).
    dr : radial width [m].
    chord, twist, sigma_p : (N_r,) chord [m], twist [rad], local solidity B c / (2 pi r).
    psi : (N_theta,) sector mid-azimuths [rad].
    e_n, e_t, e_s : (N_theta, 3) unit vectors of each azimuth in the shaft frame.
    polars : PolarTable with one row per radial station.
    c_tip, c_hub : (N_r,) Prandtl loss constants (``inf`` where a loss is switched off).
    """

    rotor: Rotor
    r: np.ndarray
    dr: float
    chord: np.ndarray
    twist: np.ndarray
    sigma_p: np.ndarray
    psi: np.ndarray
    e_n: np.ndarray
    e_t: np.ndarray
    e_s: np.ndarray
    polars: PolarTable
    c_tip: np.ndarray
    c_hub: np.ndarray

    @property
    def n_radial(self) -> int:
        return self.r.size

    @property
    def n_azimuth(self) -> int:
        return self.psi.size

    @classmethod
    def from_rotor(cls, rotor: Rotor, n_radial: int = 50, n_azimuth: int = 36,
                   tip_loss: bool = True, hub_loss: bool = True,
                   alpha_step_deg: float = DEFAULT_ALPHA_STEP_DEG) -> "RotorDisk":
        """Discretise ``rotor`` into ``n_radial`` x ``n_azimuth`` sectors (paper: 50 x 36)."""
        if n_radial < 1 or n_azimuth < 1:
            raise ModelError(f"rotor disk needs n_radial, n_azimuth >= 1, got {n_radial}, {n_azimuth}")
        blade = rotor.blade
        dr = blade.length / n_radial
        span = (np.arange(n_radial) + 0.5) * dr
        r = rotor.hub_radius + span
        chord = np.interp(span, blade.span - blade.span[0], blade.chord)
        twist = np.interp(span, blade.span - blade.span[0], blade.twist)
        losses = [bemt.station_loss_constants(rotor.n_blades, ri, rotor.hub_radius,
                                              rotor.tip_radius, tip_loss, hub_loss) for ri in r]
        psi = (np.arange(n_azimuth) + 0.5) * 2.0 * np.pi / n_azimuth
        e_x = np.array([1.0, 0.0, 0.0])
        e_r = np.stack([np.zeros_like(psi), -np.sin(psi), np.cos(psi)], axis=1)
        e_t = np.cross(e_x, e_r)
        cg, sg = math.cos(rotor.cone_angle), math.sin(rotor.cone_angle)
        e_s = cg * e_r - sg * e_x
        e_n = cg * e_x + sg * e_r
        return cls(rotor=rotor, r=r, dr=dr, chord=chord, twist=twist,
                   sigma_p=rotor.n_blades * chord / (2.0 * np.pi * r), psi=psi,
                   e_n=e_n, e_t=np.ascontiguousarray(e_t), e_s=e_s,
                   polars=tabulate_polars(blade, span + blade.span[0], alpha_step_deg),
                   c_tip=np.array([c[0] for c in losses]), c_hub=np.array([c[1] for c in losses]))

    def arrays(self) -> DiskArrays:
        rotor, p = self.rotor, self.polars
        return DiskArrays(self.r, float(self.dr), self.chord, self.twist, self.sigma_p, self.c_tip, self.c_hub,
                          self.e_n, self.e_t, self.e_s, float(rotor.n_blades), float(rotor.air_density),
                          p.cl, p.cd, float(p.alpha0), float(p.inv_dalpha))

    def sector_positions(self) -> np.ndarray:
        """Sector mid-points relative to the apex in the shaft frame, (N_r, N_theta, 3) [m]."""
        return self.r[:, None, None] * self.e_s[None, :, :]


@dataclass
class BemtState:
    """Warm-start memory of the sector solutions, and the counters of the last solve."""

    phi: np.ndarray
    slope: np.ndarray
    warm: bool = False
    n_evals: int = 0
    sectors: np.ndarray = field(default_factory=lambda: np.zeros((0, 0, bemt.N_OUT)))
    work: np.ndarray = field(default_factory=lambda: np.zeros((0, 6)))

    def memory(self) -> BemtMemory:
        return BemtMemory(self.phi, self.slope, self.sectors, self.work)

    @classmethod
    def empty(cls, disk: RotorDisk) -> "BemtState":
        shape = (disk.n_radial, disk.n_azimuth)
        return cls(phi=np.zeros(shape), slope=np.zeros(shape),
                   sectors=np.zeros(shape + (bemt.N_OUT,)), work=np.zeros((disk.n_azimuth, bemt.N_WORK + 2)))


@njit
def disk_loads_kernel(wind, omega, pitch, disk, memory, warm, hub):
    """BEMT over all sectors and the sum of their loads about the apex (Eqs. 5-6).

    Parameters
    ----------
    wind : (N_r, N_theta, 3) relative inflow (wind minus structural velocity of the
        sector point, without rotation) in the shaft frame [m/s].
    omega, pitch : rotor speed [rad/s], collective blade pitch [rad].
    disk : :class:`DiskArrays`.
    memory : :class:`BemtMemory`, warm-start memory and sector solutions, updated.
    warm : start from the previous solution.
    hub : (6,) Fx, Fy, Fz, Mx, My, Mz about the apex in the shaft frame [N, N m], written.

    Returns the total number of residual evaluations.
    """
    r, dr, chord, twist, sigma_p, c_tip, c_hub, e_n, e_t, e_s, n_blades, rho, cl, cd, alpha0, inv_dalpha = disk
    phi_state, slope_state, sectors, work = memory
    n_r = r.shape[0]
    n_t = e_n.shape[0]
    for k in range(6):
        hub[k] = 0.0
    n_eval = 0
    cos_cone = e_n[0, 0]  # e_n . e_x = cos(cone) for every azimuth
    scale = n_blades / n_t * dr
    vx = work[:, bemt.N_WORK]
    vy = work[:, bemt.N_WORK + 1]
    scratch = work[:, : bemt.N_WORK]
    for i in range(n_r):
        ri = r[i]
        for j in range(n_t):
            wx, wy, wz = wind[i, j, 0], wind[i, j, 1], wind[i, j, 2]
            vx[j] = wx * e_n[j, 0] + wy * e_n[j, 1] + wz * e_n[j, 2]
            vy[j] = omega * ri * cos_cone - (wx * e_t[j, 0] + wy * e_t[j, 1] + wz * e_t[j, 2])
        n_eval += bemt.solve_station(vx, vy, twist[i] + pitch, sigma_p[i], c_tip[i], c_hub[i],
                                     StationPolars(cl, cd, i, alpha0, inv_dalpha), phi_state[i],
                                     slope_state[i], warm, sectors[i], scratch)
        q_c = 0.5 * rho * chord[i] * scale
        for j in range(n_t):
            w = sectors[i, j, bemt.OUT_W]
            fn = q_c * w * w * sectors[i, j, bemt.OUT_CN]
            ft = q_c * w * w * sectors[i, j, bemt.OUT_CT]
            fx = fn * e_n[j, 0] + ft * e_t[j, 0]
            fy = fn * e_n[j, 1] + ft * e_t[j, 1]
            fz = fn * e_n[j, 2] + ft * e_t[j, 2]
            px, py, pz = ri * e_s[j, 0], ri * e_s[j, 1], ri * e_s[j, 2]
            add_force(hub, px, py, pz, fx, fy, fz)
    return n_eval


def disk_loads(disk: RotorDisk, wind: np.ndarray, omega: float, pitch: float,
               state: BemtState | None = None) -> np.ndarray:
    """Hub loads (Fx, Fy, Fz, Mx, My, Mz) about the apex in the shaft frame [N, N m].

    ``wind`` is the relative inflow at the sectors in the shaft frame, (N_r, N_theta, 3)
    or (3,) for a uniform inflow. With a ``state`` the solve is warm-started from it and
    it keeps the sector solutions and the number of residual evaluations.
    """
    wind = np.asarray(wind, dtype=float)
    if wind.shape == (3,):
        wind = np.broadcast_to(wind, (disk.n_radial, disk.n_azimuth, 3))
    if wind.shape != (disk.n_radial, disk.n_azimuth, 3):
        raise ValueError(f"wind must have shape (3,) or {(disk.n_radial, disk.n_azimuth, 3)}, "
                         f"got {wind.shape}")
    wind = np.ascontiguousarray(wind)
    if state is None:
        state = BemtState.empty(disk)
    hub = np.zeros(6)
    state.n_evals = disk_loads_kernel(wind, float(omega), float(pitch), disk.arrays(), state.memory(),
                                      state.warm, hub)
    state.warm = True
    return hub
