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

Curved blade (``geometry="curved"``, beyond the paper; CCBlade's construction). The
precurve c(s) (out of plane, downwind positive) and presweep w(s) (in plane, against
the motion) offset each station from the coned pitch axis: the station sits at
(-r sin(gamma) + c cos(gamma)) e_x + (r cos(gamma) + c sin(gamma)) e_r - w e_t; its local
cone gamma_i = gamma - atan(dc/ds) tilts its normal e_n; the rotation's velocity at the
offset point gives V_y = Omega (distance from the axis) and adds Omega (-w) sin(gamma_i)
to V_x (the sweep term); the element's length is measured along the curve. The tip loss
and the local solidity keep the straight-blade radius r, and Cp, Ct keep the area
pi (R_tip cos(gamma))^2, as CCBlade does. The straight blade is this with c = w = 0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import NamedTuple

import numpy as np

from fowtsim._numerics import dispatch_on_first, njit, prange, unliteral
from fowtsim._numerics.wrench import wrench_plus
from fowtsim.aero import bemt
from fowtsim.aero.dynamic_inflow import (MODE_QUASI_STEADY, DynamicInflow, InflowState, begin_step, end_step,
                                         filter_station)
from fowtsim.aero.polars import DEFAULT_ALPHA_STEP_DEG, PolarTable, StationPolars, tabulate_polars
from fowtsim.aero.unsteady_airfoil import (MODE_STEADY, AirfoilState, UnsteadyAirfoil, airfoil_station,
                                           begin_airfoil_step, end_airfoil_step)
from fowtsim.model.choices import BLADE_GEOMETRIES
from fowtsim.model.rotor import ModelError, Rotor

# hub loads in the shaft frame
HUB_FX, HUB_FY, HUB_FZ, HUB_MX, HUB_MY, HUB_MZ = range(6)


class DiskArrays(NamedTuple):
    """The disk as :func:`disk_loads_kernel` reads it (:meth:`RotorDisk.arrays`)."""

    r: np.ndarray         # (N_r,) station distance from the apex along the straight pitch axis [m]
    ds: np.ndarray        # (N_r,) element length along the blade [m]
    chord: np.ndarray     # (N_r,) chord [m]
    twist: np.ndarray     # (N_r,) twist [rad]
    sigma_p: np.ndarray   # (N_r,) local solidity B c / (2 pi r) [-]
    c_tip: np.ndarray     # (N_r,) Prandtl tip-loss constants (inf: no loss)
    c_hub: np.ndarray     # (N_r,) hub-loss constants
    axis_ratio: np.ndarray  # (N_r,) distance of the station from the shaft axis over r [-] (cos(cone) if straight)
    sweep_inflow: np.ndarray   # (N_r,) in-plane offset along the motion times sin(local cone) [m]
    e_n: np.ndarray       # (N_r, N_theta, 3) normal of the locally coned surface, shaft frame
    e_t: np.ndarray       # (N_theta, 3) direction of blade motion
    position: np.ndarray  # (N_r, N_theta, 3) sector points relative to the apex [m]
    n_blades: float       # number of blades B
    rho: float            # air density [kg/m^3]
    cl: np.ndarray        # (N_r, n_alpha) lift per station on the uniform alpha grid
    cd: np.ndarray        # (N_r, n_alpha) drag per station
    alpha0: float         # first angle of the grid [rad]
    inv_dalpha: float     # inverse grid step [1/rad]
    root_arm: np.ndarray  # (N_r,) distance of the station from the blade root along the pitch axis [m]
    flap_arm: np.ndarray  # (N_r,) arm of the normal force about y_c: root_arm cos(d) - precurve sin(d) [m]
    edge_arm_normal: np.ndarray  # (N_r,) arm of the normal force about x_c: y_c offset times sin(d) [m]
    threads: int          # threads the stations are solved on (1: one by one as the loads are summed)


class ParallelDiskArrays(DiskArrays):
    """:class:`DiskArrays` of a disk solved on several threads (:meth:`RotorDisk.with_threads`):
    only for this class does numba compile the parallel station solve into a loop, so a
    one-thread run neither compiles it nor starts numba's thread pool."""

    __slots__ = ()


class BemtMemory(NamedTuple):
    """What the BEMT keeps between solves and its scratch (:meth:`BemtState.memory`)."""

    phi: np.ndarray       # (N_r, N_theta) previous inflow angles [rad], updated in place
    slope: np.ndarray     # (N_r, N_theta) residual slopes at those roots
    sectors: np.ndarray   # (N_r, N_theta, N_OUT) per-sector solutions (previous on entry)
    work: np.ndarray      # (N_r, N_WORK + 2, N_theta) scratch, one slab per station




@dataclass(frozen=True)
class RotorDisk:
    """The packed arrays of a rotor discretised into sectors (built once per case).

    Attributes
    ----------
    r : (N_r,) distance of the station from the apex along the straight pitch axis [m]
        (``r_i = R_hub + (i - 0.5) dr`` as in Eq. 33); the tip and hub losses and the
        local solidity use it.
    dr : radial width along the pitch axis [m].
    chord, twist, sigma_p : (N_r,) chord [m], twist [rad], local solidity B c / (2 pi r).
    psi : (N_theta,) sector mid-azimuths [rad].
    e_r, e_t : (N_theta, 3) radial and blade-motion directions of each azimuth, shaft frame.
    polars : PolarTable with one row per radial station.
    c_tip, c_hub : (N_r,) Prandtl loss constants (``inf`` where a loss is switched off).
    geometry : ``"straight"`` (the blade along its coned pitch axis, the paper) or
        ``"curved"`` (the blade's precurve and presweep, as CCBlade and AeroDyn).
    cone : (N_r,) local cone angle of each station [rad] (the precone, plus the slope of
        the precurve for a curved blade).
    axis_distance : (N_r,) distance of the station from the shaft axis [m].
    axial_offset : (N_r,) position of the station along the shaft, downwind positive [m].
    in_plane_offset : (N_r,) in-plane offset along the blade motion [m] (minus the presweep).
    ds : (N_r,) element length along the (curved) blade [m].
    e_n : (N_r, N_theta, 3) normal of the locally coned surface, cos(cone) e_x + sin(cone) e_r.
    positions : (N_r, N_theta, 3) sector mid-points relative to the apex, shaft frame [m].
    inflow : the inflow model (quasi-steady or dynamic).
    airfoil : the blade sections' aerodynamics (static polars or unsteady).
    """

    rotor: Rotor
    r: np.ndarray
    dr: float
    chord: np.ndarray
    twist: np.ndarray
    sigma_p: np.ndarray
    psi: np.ndarray
    e_r: np.ndarray
    e_t: np.ndarray
    polars: PolarTable
    c_tip: np.ndarray
    c_hub: np.ndarray
    geometry: str
    cone: np.ndarray
    axis_distance: np.ndarray
    axial_offset: np.ndarray
    in_plane_offset: np.ndarray
    ds: np.ndarray
    e_n: np.ndarray
    positions: np.ndarray
    inflow: DynamicInflow = DynamicInflow()
    threads: int = 1
    airfoil: UnsteadyAirfoil = UnsteadyAirfoil()

    @property
    def n_radial(self) -> int:
        return self.r.size

    @property
    def n_azimuth(self) -> int:
        return self.psi.size

    @property
    def is_curved(self) -> bool:
        """Whether the stations sit off the straight coned pitch axis."""
        return self.geometry == "curved" and self.rotor.blade.is_curved

    @classmethod
    def from_rotor(cls, rotor: Rotor, n_radial: int = 50, n_azimuth: int = 36,
                   tip_loss: bool = True, hub_loss: bool = True,
                   alpha_step_deg: float = DEFAULT_ALPHA_STEP_DEG, geometry: str = "straight",
                   inflow: DynamicInflow | None = None) -> "RotorDisk":
        """Discretise ``rotor`` into ``n_radial`` x ``n_azimuth`` sectors (paper: 50 x 36)."""
        if n_radial < 1 or n_azimuth < 1:
            raise ModelError(f"rotor disk needs n_radial, n_azimuth >= 1, got {n_radial}, {n_azimuth}")
        if geometry not in BLADE_GEOMETRIES:
            raise ModelError(f"blade geometry must be one of {BLADE_GEOMETRIES}, got {geometry!r}")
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
        e_t = np.ascontiguousarray(np.cross(e_x, e_r))
        gamma = rotor.cone_angle
        cg, sg = math.cos(gamma), math.sin(gamma)
        if geometry == "curved" and blade.is_curved:  # == is_curved of the disk being built
            cone, axis_distance, axial_offset, in_plane_offset, ds = _curved_stations(rotor, span, dr)
            c, s = np.cos(cone)[:, None, None], np.sin(cone)[:, None, None]
            e_n = c * e_x + s * e_r[None, :, :]
            positions = (axial_offset[:, None, None] * e_x + axis_distance[:, None, None] * e_r[None, :, :]
                         + in_plane_offset[:, None, None] * e_t[None, :, :])
        else:
            cone, axis_distance, axial_offset = np.full(n_radial, gamma), r * cg, -r * sg
            in_plane_offset, ds = np.zeros(n_radial), np.full(n_radial, dr)
            e_n = np.broadcast_to(cg * e_x + sg * e_r, (n_radial, n_azimuth, 3))
            positions = r[:, None, None] * (cg * e_r - sg * e_x)[None, :, :]
        return cls(rotor=rotor, r=r, dr=dr, chord=chord, twist=twist,
                   sigma_p=rotor.n_blades * chord / (2.0 * np.pi * r), psi=psi, e_r=e_r, e_t=e_t,
                   polars=tabulate_polars(blade, span + blade.span[0], alpha_step_deg),
                   c_tip=np.array([c[0] for c in losses]), c_hub=np.array([c[1] for c in losses]),
                   geometry=geometry, cone=cone, axis_distance=axis_distance, axial_offset=axial_offset,
                   in_plane_offset=in_plane_offset, ds=ds, e_n=np.ascontiguousarray(e_n),
                   positions=np.ascontiguousarray(positions), inflow=inflow or DynamicInflow())

    def with_inflow(self, inflow: DynamicInflow) -> "RotorDisk":
        """The same disk with another inflow model."""
        return replace(self, inflow=inflow)

    def with_airfoil(self, airfoil: UnsteadyAirfoil) -> "RotorDisk":
        """The same disk with another model of the blade sections' aerodynamics."""
        return replace(self, airfoil=airfoil)

    def with_threads(self, threads: int) -> "RotorDisk":
        """The same disk solved on ``threads`` threads (the stations in parallel; the loads
        are summed in the same order, so every result is the same bit for bit). The
        process's numba pool must have them (:func:`fowtsim._numerics.set_threads`)."""
        if not (isinstance(threads, (int, np.integer)) and threads >= 1):
            raise ModelError(f"threads must be a whole number >= 1, got {threads!r}")
        return replace(self, threads=int(threads))

    def arrays(self) -> DiskArrays:
        rotor, p = self.rotor, self.polars
        sweep_inflow = self.in_plane_offset * np.sin(self.cone)
        # a straight blade: exactly cos(precone), so V_y is Omega r cos(precone) as Eq. (3) writes it
        axis_ratio = self.axis_distance / self.r if self.is_curved else np.full(self.n_radial,
                                                                                 math.cos(rotor.cone_angle))
        cls = ParallelDiskArrays if self.threads > 1 else DiskArrays
        return cls(self.r, self.ds, self.chord, self.twist, self.sigma_p, self.c_tip, self.c_hub,
                   axis_ratio, sweep_inflow, self.e_n, self.e_t, self.positions,
                   float(rotor.n_blades), float(rotor.air_density),
                   p.cl, p.cd, float(p.alpha0), float(p.inv_dalpha), *self.root_arms(), int(self.threads))

    def root_arms(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Arms of a station's loads about the blade root in the blade's coned frame
        (x_c the coned surface's normal, y_c against the motion, z_c the straight pitch
        axis): (root_arm, flap_arm, edge_arm_normal). A curved station sits at x_c = its
        precurve and y_c = minus its in-plane offset, and its normal force leans by
        d = local cone - precone towards z_c, so (p x F) gives M_yc = F_n (z cos d - x sin d)
        and M_xc = F_t z + F_n y sin d; a straight blade has d = x = y = 0."""
        arm = self.r - self.rotor.hub_radius
        if not self.is_curved:
            return arm, arm.copy(), np.zeros(self.n_radial)
        gamma = self.rotor.cone_angle
        lean = self.cone - gamma
        precurve = self.axial_offset * math.cos(gamma) + self.axis_distance * math.sin(gamma)
        return arm, arm * np.cos(lean) - precurve * np.sin(lean), -self.in_plane_offset * np.sin(lean)

    def inflow_state(self) -> InflowState:
        """A fresh state of the inflow model for this disk."""
        return self.inflow.state(self.axis_distance, self.n_azimuth)

    def airfoil_state(self) -> AirfoilState:
        """A fresh state of the unsteady airfoil model for this disk."""
        return self.airfoil.state(self.polars, self.chord, self.n_azimuth)

    def sector_positions(self) -> np.ndarray:
        """Sector mid-points relative to the apex in the shaft frame, (N_r, N_theta, 3) [m]."""
        return self.positions


def _curved_stations(rotor: Rotor, span: np.ndarray, dr: float):
    """Cone angle, distance from the axis, position along the shaft, in-plane offset and
    element length of stations at ``span`` of a curved blade (CCBlade's construction):
    the offsets are taken in the coned blade frame, the local cone from the precurve's
    slope over the element, the element length along the curve."""
    blade = rotor.blade
    at = blade.span - blade.span[0]
    crv = blade.precurve if blade.precurve.size else np.zeros(at.size)
    swp = blade.presweep if blade.presweep.size else np.zeros(at.size)
    gamma = rotor.cone_angle
    cg, sg = math.cos(gamma), math.sin(gamma)
    lo, hi = span - 0.5 * dr, span + 0.5 * dr
    d_crv = np.interp(hi, at, crv) - np.interp(lo, at, crv)
    d_swp = np.interp(hi, at, swp) - np.interp(lo, at, swp)
    c_mid = np.interp(span, at, crv)
    w_mid = np.interp(span, at, swp)
    r = rotor.hub_radius + span
    # precurve positive downwind: a downwind slope reduces the (upwind-positive) cone
    cone = gamma - np.arctan2(d_crv, dr)
    axis_distance = r * cg + c_mid * sg
    axial_offset = -r * sg + c_mid * cg
    ds = np.sqrt(dr * dr + d_crv * d_crv + d_swp * d_swp)
    return cone, axis_distance, axial_offset, -w_mid, ds


@dataclass
class BemtState:
    """Warm-start memory of the sector solutions, and the counters of the last solve."""

    phi: np.ndarray
    slope: np.ndarray
    warm: bool = False
    n_evals: int = 0
    sectors: np.ndarray = field(default_factory=lambda: np.zeros((0, 0, bemt.N_OUT)))
    work: np.ndarray = field(default_factory=lambda: np.zeros((0, bemt.N_WORK + 2, 0)))

    def memory(self) -> BemtMemory:
        return BemtMemory(self.phi, self.slope, self.sectors, self.work)

    def copy(self) -> "BemtState":
        """The same state in arrays of its own (a later solve from either leaves the other)."""
        return BemtState(phi=self.phi.copy(), slope=self.slope.copy(), warm=self.warm, n_evals=self.n_evals,
                         sectors=self.sectors.copy(), work=self.work.copy())

    @classmethod
    def empty(cls, disk: RotorDisk) -> "BemtState":
        shape = (disk.n_radial, disk.n_azimuth)
        return cls(phi=np.zeros(shape), slope=np.zeros(shape),
                   sectors=np.zeros(shape + (bemt.N_OUT,)),
                   work=np.zeros((disk.n_radial, bemt.N_WORK + 2, disk.n_azimuth)))


@njit(inline="always")
def _station_inflow(i, wind, omega, disk, vx, vy):
    """Axial and tangential inflow of station i's sectors (Eq. 3 without induction)."""
    e_n, e_t = disk.e_n, disk.e_t
    rot = omega * disk.r[i] * disk.axis_ratio[i]
    sweep = omega * disk.sweep_inflow[i]
    for j in range(e_t.shape[0]):
        wx, wy, wz = wind[i, j, 0], wind[i, j, 1], wind[i, j, 2]
        vx[j] = wx * e_n[i, j, 0] + wy * e_n[i, j, 1] + wz * e_n[i, j, 2] + sweep
        vy[j] = rot - (wx * e_t[j, 0] + wy * e_t[j, 1] + wz * e_t[j, 2])


@njit(inline="always")
def _sector_force(i, j, disk, sectors, q_c):
    """Sector (i, j)'s force (Eqs. 5-6) in the shaft frame; ``q_c`` is the station's
    0.5 rho c B / N_theta ds."""
    e_n, e_t = disk.e_n, disk.e_t
    w = sectors[i, j, bemt.OUT_W]
    fn = q_c * w * w * sectors[i, j, bemt.OUT_CN]
    ft = q_c * w * w * sectors[i, j, bemt.OUT_CT]
    return (fn * e_n[i, j, 0] + ft * e_t[j, 0], fn * e_n[i, j, 1] + ft * e_t[j, 1],
            fn * e_n[i, j, 2] + ft * e_t[j, 2])


@njit(inline="always")
def _station_dynamic_pressure(i, disk):
    return 0.5 * disk.rho * disk.chord[i] * (disk.n_blades / disk.e_t.shape[0] * disk.ds[i])


@njit(inline="always")
def station_loads(i, disk, sectors):
    """Station i's sector loads (Eqs. 5-6) summed over its sectors: (Fx, Fy, Fz, Mx, My,
    Mz) about the apex in the shaft frame. The disk's loads are these added station by
    station (:func:`add_station_loads`), the one order of every path; on a threaded step
    they are made beside the station's solve (:func:`store_station_loads`), so that only
    the sum of the stations' is left to one thread."""
    position = disk.position
    q_c = _station_dynamic_pressure(i, disk)
    w = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    for j in range(disk.e_t.shape[0]):
        fx, fy, fz = _sector_force(i, j, disk, sectors, q_c)
        w = wrench_plus(w, position[i, j, 0], position[i, j, 1], position[i, j, 2], fx, fy, fz)
    return w


@njit  # not inlined: in the threaded step's prange body numba's parfor pass mistook the
# sums' scalars for the loop's own (the two-thread run's loads went wrong, 2026-12-22)
def store_station_loads(i, disk, sectors, work):
    """:func:`station_loads` of station i into the first column of the first six rows of
    its scratch slab ``work[i]``, free once its solve is done."""
    f0, f1, f2, f3, f4, f5 = station_loads(i, disk, sectors)
    work[i, 0, 0] = f0
    work[i, 1, 0] = f1
    work[i, 2, 0] = f2
    work[i, 3, 0] = f3
    work[i, 4, 0] = f4
    work[i, 5, 0] = f5


@njit(inline="always")
def add_station_loads(hub, loads):
    """``hub`` (6,) += a station's ``loads`` (:func:`station_loads`)."""
    for k in range(6):
        hub[k] += loads[k]


@njit(inline="always")
def _add_stored_station_loads(work, n_r, hub):
    """Add the stations' loads that :func:`store_station_loads` left in their slabs to
    ``hub``, station by station. Until 2026-12-22 the sectors' terms were stored and summed
    here, one running sum over the disk's 1800 sectors on the main thread alone of a
    threaded step (2.1 us a step, its operands from the L2 cache); now the stations' threads
    sum their own sectors and 50 sums are left."""
    h0, h1, h2, h3, h4, h5 = hub[0], hub[1], hub[2], hub[3], hub[4], hub[5]
    for i in range(n_r):
        h0 += work[i, 0, 0]
        h1 += work[i, 1, 0]
        h2 += work[i, 2, 0]
        h3 += work[i, 3, 0]
        h4 += work[i, 4, 0]
        h5 += work[i, 5, 0]
    hub[0], hub[1], hub[2], hub[3], hub[4], hub[5] = h0, h1, h2, h3, h4, h5


@njit(inline="always")
def solve_one_station(i, slab, wind, omega, pitch, disk, memory, warm):
    """The BEMT of station i's sectors in scratch slab ``slab``; residual evaluations.
    Stations are independent: each writes only its own rows of the memory and its slab."""
    phi_state, slope_state, sectors, work = memory
    vx = work[slab, bemt.N_WORK]
    vy = work[slab, bemt.N_WORK + 1]
    _station_inflow(i, wind, omega, disk, vx, vy)
    # one compiled solve for every caller: a signed index (a prange's is unsigned) and warm
    # typed as a flag, not as the constant some callers pass
    polars = StationPolars(disk.cl, disk.cd, np.int64(i), disk.alpha0, disk.inv_dalpha)
    return bemt.solve_station(vx, vy, disk.twist[i] + pitch, disk.sigma_p[i], disk.c_tip[i], disk.c_hub[i],
                              polars, phi_state[i], slope_state[i], unliteral(warm), sectors[i],
                              work[slab, : bemt.N_WORK])


@njit(parallel=True)
def _solve_stations_parallel(wind, omega, pitch, disk, memory, warm):
    # the stations are independent: each writes only its own rows of the memory and its
    # own scratch slab
    n_eval = 0
    for i in prange(disk.r.shape[0]):
        n_eval += solve_one_station(i, i, wind, omega, pitch, disk, memory, warm)
    return n_eval


def solve_stations_first(disk, wind, omega, pitch, memory, warm):
    """Solve every station before the loads are summed and return the residual
    evaluations (a :class:`ParallelDiskArrays`: on numba's threads), or -1: the stations are
    solved one by one as the loads are summed (:class:`DiskArrays`). Compiled code only."""
    raise NotImplementedError("compiled code only")


def _stations_in_the_loads_loop(disk, wind, omega, pitch, memory, warm):
    return -1


def _stations_in_parallel(disk, wind, omega, pitch, memory, warm):
    return _solve_stations_parallel(wind, omega, pitch, disk, memory, warm)


dispatch_on_first(solve_stations_first, {DiskArrays: _stations_in_the_loads_loop,
                                         ParallelDiskArrays: _stations_in_parallel})


@njit
def disk_loads_kernel(t, wind, omega, pitch, disk, memory, inflow, airfoil, warm, hub):
    """BEMT over all sectors and the sum of their loads about the apex (Eqs. 5-6).

    Parameters
    ----------
    t : time [s] (the dynamic inflow's and the unsteady airfoil's clock).
    wind : (N_r, N_theta, 3) relative inflow (wind minus structural velocity of the
        sector point, without rotation) in the shaft frame [m/s].
    omega, pitch : rotor speed [rad/s], collective blade pitch [rad].
    disk : :class:`DiskArrays`.
    memory : :class:`BemtMemory`, warm-start memory and sector solutions, updated.
    inflow : :class:`fowtsim.aero.dynamic_inflow.InflowState`; with a dynamic model the
        loads come from the filtered induction (a cold solve restarts the filter at the
        steady solution).
    airfoil : :class:`fowtsim.aero.unsteady_airfoil.AirfoilState`; with the unsteady
        model the loads come from its coefficients at the sectors' angles of attack
        (a cold solve restarts it at the steady solution).
    warm : start from the previous solution.
    hub : (6,) Fx, Fy, Fz, Mx, My, Mz about the apex in the shaft frame [N, N m], written.

    Returns the total number of residual evaluations.
    """
    return disk_loads_solved(t, wind, omega, pitch, disk, memory, inflow, airfoil, warm, hub,
                             solve_stations_first(disk, wind, omega, pitch, memory, warm), False)


@njit(inline="always")
def disk_loads_solved(t, wind, omega, pitch, disk, memory, inflow, airfoil, warm, hub, solved, terms_ready):
    """:func:`disk_loads_kernel` once the stations may have been solved: ``solved`` >= 0
    is the residual evaluations of a solve of every station (each in its own slab of
    the scratch) done before, -1 solves them here one by one as the loads are summed.
    ``terms_ready`` (quasi-steady inflow and steady airfoil only): that solve also left
    each station's loads, summed over its sectors, in the first column of the first six
    rows of its slab (:func:`store_station_loads`), and only their sum is made here."""
    sectors, work = memory.sectors, memory.work
    n_r = disk.r.shape[0]
    n_t = disk.e_t.shape[0]
    for k in range(6):
        hub[k] = 0.0
    if terms_ready:
        _add_stored_station_loads(work, n_r, hub)
        return solved
    n_eval = solved
    parallel = n_eval >= 0
    if not parallel:
        n_eval = 0
    dynamic = inflow.mode != MODE_QUASI_STEADY
    unsteady = airfoil.mode != MODE_STEADY
    old, new, h, tau1 = 0, 1, 0.0, 0.0
    if dynamic:
        old, new, h, tau1 = begin_step(t, inflow, not warm)
    ua_old, ua_new, ua_h, pitch_rate = 0, 1, 0.0, 0.0
    if unsteady:
        ua_old, ua_new, ua_h, pitch_old = begin_airfoil_step(t, airfoil, not warm, pitch)
        if ua_h > 0.0:
            pitch_rate = (pitch - pitch_old) / ua_h
    a_sum = 0.0
    u0_sum = 0.0
    # loads (and the dynamic filter's means) are summed station by station in one order,
    # whether the stations were solved here or in parallel above
    for i in range(n_r):
        # solved in this loop, one scratch slab serves every station (it stays in the L1
        # cache); the parallel solve left one per station
        slab = i if parallel else 0
        if not parallel:
            n_eval += solve_one_station(i, slab, wind, omega, pitch, disk, memory, warm)
        polars = StationPolars(disk.cl, disk.cd, i, disk.alpha0, disk.inv_dalpha)
        station = sectors
        if dynamic:
            # the filtered induction of this station, then its loads from it
            filter_station(i, sectors[i], inflow, old, new, h, tau1)
            w_dyn, out = inflow.w, inflow.sectors
            vx = work[slab, bemt.N_WORK]
            vy = work[slab, bemt.N_WORK + 1]
            theta = disk.twist[i] + pitch
            for j in range(n_t):
                a_sum += sectors[i, j, bemt.OUT_A]
                u0_sum += vx[j]
                bemt.sector_at_induction(vx[j], vy[j], w_dyn[new, i, j, 0], w_dyn[new, i, j, 1], theta, polars,
                                         sectors[i, j], out[i, j])
            station = out
        if unsteady:
            airfoil_station(i, station[i], airfoil, ua_old, ua_new, ua_h, omega, pitch_rate, polars)
            station = airfoil.sectors
        # the station's loads, then their sum, as a threaded step makes them: one path for
        # both, the same sums bit for bit (the same products added in the same order)
        add_station_loads(hub, station_loads(i, disk, station))
    if dynamic:
        end_step(inflow, a_sum / (n_r * n_t), u0_sum / (n_r * n_t))
    if unsteady:
        end_airfoil_step(airfoil)
    return n_eval


@njit
def load_sectors(memory, inflow, airfoil):
    """The sector solutions the loads were summed from (:func:`disk_loads_kernel`): the
    unsteady airfoil's, the dynamic inflow's or the BEMT's own."""
    if airfoil.mode != MODE_STEADY:
        return airfoil.sectors
    if inflow.mode != MODE_QUASI_STEADY:
        return inflow.sectors
    return memory.sectors


@njit
def blade_root_aero(psi, disk, sectors, root):
    """Aerodynamic root moments of the blades, blade k at azimuth psi + 2 pi k / B (from
    the upward position in the direction of rotation): ``root[2 k]`` in-plane (about the
    coned blade's x_c, the normal of the coned surface: ElastoDyn's RootMxc) and
    ``root[2 k + 1]`` out-of-plane (about y_c, against the blade's motion: RootMyc) [N m],
    for at most ``root.size // 2`` blades.

    A blade's load per length is its sector's times N_theta / B (a sector carries B / N_theta
    of the annulus, Eq. 5), taken linearly in azimuth between the two sectors whose centres
    bracket the blade; the arms are :meth:`RotorDisk.root_arms` (a curved blade's precurve,
    presweep and local cone included)."""
    n_r, n_t = sectors.shape[0], sectors.shape[1]
    n_b = int(disk.n_blades)
    two_pi = 2.0 * math.pi
    for k in range(root.size):
        root[k] = math.nan
    for b in range(min(n_b, root.size // 2)):
        a = (psi + two_pi * b / n_b) % two_pi
        x = a * n_t / two_pi - 0.5
        j = math.floor(x)
        w = x - j
        j0 = int(j) % n_t
        j1 = (j0 + 1) % n_t
        edge = 0.0
        flap = 0.0
        for i in range(n_r):
            q = 0.5 * disk.rho * disk.chord[i] * disk.ds[i]
            w0 = sectors[i, j0, bemt.OUT_W]
            w1 = sectors[i, j1, bemt.OUT_W]
            normal = (1.0 - w) * w0 * w0 * sectors[i, j0, bemt.OUT_CN] + w * w1 * w1 * sectors[i, j1, bemt.OUT_CN]
            tangential = (1.0 - w) * w0 * w0 * sectors[i, j0, bemt.OUT_CT] + w * w1 * w1 * sectors[i, j1, bemt.OUT_CT]
            flap += q * disk.flap_arm[i] * normal
            edge += q * disk.root_arm[i] * tangential + q * disk.edge_arm_normal[i] * normal
        root[2 * b] = edge
        root[2 * b + 1] = flap


_STEADY_INFLOW = DynamicInflow()  # steady loads: the induction in equilibrium with them
_STEADY_AIRFOIL = UnsteadyAirfoil()  # and the sections on their static polars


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
    state.n_evals = disk_loads_kernel(0.0, wind, float(omega), float(pitch), disk.arrays(), state.memory(),
                                      _STEADY_INFLOW.state(disk.axis_distance, 0),
                                      _STEADY_AIRFOIL.state(disk.polars, disk.chord, 0), state.warm, hub)
    state.warm = True
    return hub
