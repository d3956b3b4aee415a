"""Full-field wind on a regular y-z grid in time (the TurbSim layout), its compiled
interpolation at arbitrary points, and the rotor-disk average of Eqs. (32)-(33).

Sampling conventions
--------------------
* Bilinear in (y, z), linear in time.
* Frozen turbulence (Taylor): the field is a y-z plane at x = 0 convected downwind at
  ``propagation_speed``; a point at downwind position x sees the plane of time
  ``t - x / propagation_speed``. This is what OpenFAST's InflowWind does with TurbSim
  full fields, so a rotor that surges or pitches downwind samples the field consistently.
* A point outside the grid in y or z takes the value on the nearest grid edge (constant
  extrapolation), never zero; :meth:`WindField.check_covers` rejects a grid that does not
  cover the rotor at set-up, so this only guards against small excursions of a moving rotor.
* Times beyond the field wrap around if the field is periodic, otherwise take the last plane.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from fowtsim._numerics import njit
from fowtsim.errors import ModelError


class WindFieldError(ModelError):
    """A wind field that cannot serve the requested use (names what is wrong)."""


class WindGrid(NamedTuple):
    """A full field as :func:`sample_field` reads it (built by :meth:`WindField.grid`)."""

    flat: np.ndarray   # the velocities u[it, iz, iy, k] (k = u, v, w) [m/s] as one row: a C-order view
    nt: int            # planes in time
    nz: int            # heights
    ny: int            # lateral points
    y0: float          # first lateral coordinate [m]
    inv_dy: float      # 1 / lateral spacing [1/m] (0 for a single column)
    z0: float          # first height [m]
    inv_dz: float      # 1 / vertical spacing [1/m] (0 for a single row)
    inv_dt: float      # 1 / time step [1/s]
    speed: float       # propagation speed of the frozen field [m/s]
    periodic: bool     # the field repeats after nt dt


class SampleWork(NamedTuple):
    """Work arrays of :func:`sample_field` for n points (:func:`sample_work`)."""

    offsets: np.ndarray  # (n,) int64 offset of each point's first corner in the flat field
    weights: np.ndarray  # (5, n) corner weights in z and time, then the weight in y


@dataclass(frozen=True)
class WindField:
    """Velocities ``u[it, iz, iy, k]`` (k = u, v, w along x, y, z) [m/s].

    Parameters
    ----------
    y : (ny,) uniform lateral coordinates [m] (y to port, OpenFAST convention)
    z : (nz,) uniform heights above still water level or ground [m]
    dt : time step [s]
    u : (nt, nz, ny, 3) float32 or float64 velocities [m/s]
    propagation_speed : convection speed of the frozen field [m/s] (usually the mean
        hub-height speed)
    periodic : whether the field repeats after ``nt * dt``
    """

    y: np.ndarray
    z: np.ndarray
    dt: float
    u: np.ndarray
    propagation_speed: float
    periodic: bool = False

    def __post_init__(self) -> None:
        y = np.asarray(self.y, float)
        z = np.asarray(self.z, float)
        object.__setattr__(self, "y", y)
        object.__setattr__(self, "z", z)
        if self.u.ndim != 4 or self.u.shape[1:] != (z.size, y.size, 3):
            raise WindFieldError(f"u must have shape (nt, {z.size}, {y.size}, 3), got {self.u.shape}")
        if self.dt <= 0:
            raise WindFieldError(f"time step must be positive, got {self.dt}")
        if self.propagation_speed <= 0:
            raise WindFieldError(f"propagation speed must be positive, got {self.propagation_speed}")
        if not self.u.flags.c_contiguous:
            object.__setattr__(self, "u", np.ascontiguousarray(self.u))
        object.__setattr__(self, "_work", {})  # per point count: interpolation work arrays
        for name, c in (("y", y), ("z", z)):
            if c.size >= 2 and not np.allclose(np.diff(c), c[1] - c[0], rtol=1e-6, atol=1e-9):
                raise WindFieldError(f"{name} grid must be uniform")
            if c.size >= 2 and c[1] <= c[0]:
                raise WindFieldError(f"{name} grid must be increasing")

    @property
    def n_steps(self) -> int:
        return self.u.shape[0]

    @property
    def duration(self) -> float:
        """Time covered by the planes [s] (a periodic field repeats after this)."""
        return self.n_steps * self.dt if self.periodic else (self.n_steps - 1) * self.dt

    def check_covers(self, hub_y: float, hub_z: float, radius: float) -> None:
        """Raise :class:`WindFieldError` unless the grid covers a disk of ``radius``."""
        tol = 1e-6
        if (self.y[0] > hub_y - radius + tol or self.y[-1] < hub_y + radius - tol
                or self.z[0] > hub_z - radius + tol or self.z[-1] < hub_z + radius - tol):
            raise WindFieldError(
                f"wind grid y {self.y[0]:g}..{self.y[-1]:g} m, z {self.z[0]:g}..{self.z[-1]:g} m "
                f"does not cover the rotor (centre y={hub_y:g}, z={hub_z:g} m, radius {radius:g} m)")

    def sample(self, t: float, points: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
        """Velocities (n, 3) at time ``t`` and points (n, 3) = (x, y, z) [m]."""
        xyz = np.ascontiguousarray(np.asarray(points, dtype=float).reshape(-1, 3).T)
        n = xyz.shape[1]
        if out is None:
            out = np.empty((n, 3))
        work = self._work.get(n)
        if work is None:
            work = sample_work(n)
            self._work[n] = work
        sample_field(self.grid(), float(t), xyz, out, work)
        return out

    def grid(self) -> WindGrid:
        """The field as the compiled interpolation reads it."""
        nt, nz, ny, _ = self.u.shape
        return WindGrid(self.u.reshape(-1), nt, nz, ny, float(self.y[0]), _inv_step(self.y), float(self.z[0]),
                        _inv_step(self.z), 1.0 / self.dt, float(self.propagation_speed), bool(self.periodic))


def _inv_step(c: np.ndarray) -> float:
    return 1.0 / (c[1] - c[0]) if c.size > 1 else 0.0


def sample_work(n_points: int) -> SampleWork:
    """Work arrays of :func:`sample_field` for ``n_points`` points."""
    return SampleWork(np.empty(n_points, np.int64), np.empty((5, n_points)))


@njit(fastmath=True)
def sample_field(grid, t, xyz, out, work):
    """Compiled interpolation of the field ``grid`` (:class:`WindGrid`) at time ``t``;
    writes ``out`` (n, 3).

    ``xyz`` (3, n) holds the points' x, y and z coordinates, one row per axis, so that the
    first pass reads unit-stride rows. Two passes: the first turns positions into the
    offset of each point's first corner and its weights (branch-free, no memory gathers, so
    it vectorises); the second gathers, for each point, the four runs of six values (u, v,
    w at y_j and y_j+1) of its two z rows in its two time planes. Indices are unsigned so
    that no negative-index wraparound is compiled into the gathers (they are non-negative
    by construction); that check alone cost a third of the time. ``work`` is a
    :class:`SampleWork` for n points. fastmath is safe here: every
    quantity is finite. The arithmetic is float64 whatever the field's precision.
    Positions outside the grid are clamped to its edges; a periodic field wraps in time,
    a non-periodic one holds its first and last planes.
    """
    # the field as one row, components adjacent, then y, z, time: a reshape here cost a
    # call of numba's reshape helper per station and step
    flat, nt, nz, ny, y0, inv_dy, z0, inv_dz, inv_dt, speed, periodic = grid
    offsets, weights = work
    row = ny * 3
    plane = nz * row
    period = float(nt)
    inv_period = 1.0 / period
    t_max = nt - 1.0
    y_max = max(ny - 1.0, 0.0)
    z_max = max(nz - 1.0, 0.0)
    iy_max = max(ny - 2, 0)
    iz_max = max(nz - 2, 0)
    dy = np.uint64(3 if ny > 1 else 0)
    dz = np.uint64(row if nz > 1 else 0)
    tau_t = t * inv_dt
    tau_x = inv_dt / speed
    n = xyz.shape[1]
    tau = weights[4]  # the time coordinate, until the last weight overwrites it
    if periodic:
        for p in range(n):
            s = tau_t - xyz[0, p] * tau_x
            tau[p] = s - period * np.floor(s * inv_period)
    else:
        for p in range(n):
            tau[p] = min(max(tau_t - xyz[0, p] * tau_x, 0.0), t_max)
    for p in range(n):
        st = tau[p]
        sy = min(max((xyz[1, p] - y0) * inv_dy, 0.0), y_max)
        sz = min(max((xyz[2, p] - z0) * inv_dz, 0.0), z_max)
        it = min(int(st), nt - 1)
        iy = min(int(sy), iy_max)
        iz = min(int(sz), iz_max)
        offsets[p] = it * plane + iz * row + iy * 3
        wt = st - it
        wz = sz - iz
        weights[0, p] = (1.0 - wt) * (1.0 - wz)
        weights[1, p] = (1.0 - wt) * wz
        weights[2, p] = wt * (1.0 - wz)
        weights[3, p] = wt * wz
        weights[4, p] = sy - iy
    last = (nt - 1) * plane
    wrap = last if periodic else 0
    for p in range(n):
        c0 = offsets[p]
        # the next time plane: one plane on, except from the last (wrap, or hold)
        c1 = c0 + plane if c0 < last else c0 - wrap
        w0 = weights[0, p]
        w1 = weights[1, p]
        w2 = weights[2, p]
        w3 = weights[3, p]
        wy = weights[4, p]
        for k in range(3):
            a0 = np.uint64(c0 + k)
            a1 = np.uint64(c1 + k)
            lo = w0 * flat[a0] + w1 * flat[a0 + dz] + w2 * flat[a1] + w3 * flat[a1 + dz]
            hi = w0 * flat[a0 + dy] + w1 * flat[a0 + dz + dy] + w2 * flat[a1 + dy] + w3 * flat[a1 + dz + dy]
            out[p, k] = lo + wy * (hi - lo)


def steady_field(mean_speed: float, hub_height: float, shear_exponent: float = 0.0,
                 width: float = 260.0, n_points: int = 21, duration: float = 0.0,
                 dt: float = 1.0) -> WindField:
    """Steady wind with power-law shear ``U(z) = mean_speed (z / hub_height)^alpha``.

    Default exponent 0 (uniform); the paper's offshore value is 0.14.
    """
    if mean_speed <= 0:
        raise WindFieldError(f"mean wind speed must be positive, got {mean_speed}")
    half = 0.5 * width
    y = np.linspace(-half, half, n_points)
    z = np.linspace(hub_height - half, hub_height + half, n_points)
    if z[0] <= 0:
        raise WindFieldError(f"grid of width {width} m reaches below z = 0 at hub height {hub_height} m")
    profile = mean_speed * (z / hub_height) ** shear_exponent
    nt = max(int(round(duration / dt)) + 1, 2)
    u = np.zeros((nt, z.size, y.size, 3))
    u[..., 0] = profile[None, :, None]
    return WindField(y=y, z=z, dt=dt, u=u, propagation_speed=mean_speed)


def disk_points(hub_height: float, hub_radius: float, rotor_radius: float, n_radial: int = 50,
                n_azimuth: int = 36, hub_y: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
    """Points (n_r * n_theta, 3) of Eq. (33) on the rotor plane x = 0, and their area weights.

    ``r_i = R_hub + (i - 0.5) dr`` and ``theta_j = (j - 0.5) dtheta``; the point is
    ``(0, r_i cos(theta_j), H + r_i sin(theta_j))`` with weight ``r_i dr dtheta / S``.
    """
    dr = (rotor_radius - hub_radius) / n_radial
    r = hub_radius + (np.arange(n_radial) + 0.5) * dr
    theta = (np.arange(n_azimuth) + 0.5) * 2 * np.pi / n_azimuth
    rr, tt = np.meshgrid(r, theta, indexing="ij")
    pts = np.zeros((n_radial * n_azimuth, 3))
    pts[:, 1] = hub_y + (rr * np.cos(tt)).ravel()
    pts[:, 2] = hub_height + (rr * np.sin(tt)).ravel()
    area = np.pi * (rotor_radius**2 - hub_radius**2)
    weights = (rr * dr * 2 * np.pi / n_azimuth).ravel() / area
    return pts, weights


def rotor_average_series(field: WindField, hub_height: float, hub_radius: float,
                         rotor_radius: float, n_radial: int = 50, n_azimuth: int = 36,
                         times: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Hub-height wind (HHwind) and rotor-disk-averaged wind (RAwind, Eq. 33) in time.

    Returns (hh, ra), the u component at the hub point and the area-weighted average of u
    over the disk, at ``times`` (default: the field's own time steps).
    """
    field.check_covers(0.0, hub_height, rotor_radius)
    pts, weights = disk_points(hub_height, hub_radius, rotor_radius, n_radial, n_azimuth)
    if times is None:
        times = np.arange(field.n_steps) * field.dt
    hub = np.array([[0.0, 0.0, hub_height]])
    hh = np.empty(len(times))
    ra = np.empty(len(times))
    buf = np.empty((pts.shape[0], 3))
    hub_buf = np.empty((1, 3))
    for k, t in enumerate(times):
        field.sample(t, pts, buf)
        ra[k] = weights @ buf[:, 0]
        field.sample(t, hub, hub_buf)
        hh[k] = hub_buf[0, 0]
    return hh, ra
