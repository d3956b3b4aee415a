"""IEC 61400-1 (ed. 3) turbulent wind: Kaimal spectra, exponential coherence, normal
turbulence model (NTM), power-law mean shear, on a TurbSim-like y-z grid.

Method (Veers 1988, as TurbSim): for each frequency f_m the u-components of all grid
points get Fourier amplitudes A(f_m) = sqrt(2 S_u(f_m) df) H(f_m) e^{i theta}, with H
the Cholesky factor of the coherence matrix and theta independent uniform phases; v and
w are incoherent between points (the IEC model prescribes coherence for u only). Each
point's series is then an inverse real FFT, so the field is periodic over its duration.

Why it is fast: the IEC coherence exp(-12 sqrt((f r / V)^2 + (0.12 r / L_c)^2)) equals
exp(-kappa(f) r) with kappa(f) = 12 sqrt((f/V)^2 + (0.12/L_c)^2): the whole matrix
depends on the frequency only through kappa. Frequencies are therefore grouped into
bands of nearly equal kappa (relative width ``kappa_tolerance``, 0.5 % by default; the
coherence then changes by at most kappa_tolerance * kappa r / 2 within a band), one
Cholesky factor serves a whole band through one matrix product, and above the frequency
where exp(-kappa dr_min) < 1e-9 the matrix is the identity and no factor is needed at
all. pyconturb instead factorises a 3 n x 3 n matrix at every frequency (218 s for a
60 s box here; this takes seconds for an hour).

Memory is the other half of the time: on a virtual machine the first touch of a page can
be dear (about 12 ms per MB on one host, 0.4-1.3 ms on another, against 0.2 ms once
touched), so the generator touches as
little as it can: one buffer of uniform draws reused by the three components, the phasors
made from them on the fly inside a compiled kernel (never stored), the coherent
frequencies' spectrum (about a fifth of them) kept for all points, and the inverse FFT
done one z row of points at a time into small reused buffers before the float32 field,
stored three rows at a time (neighbours in the field's memory). The coherence matrix of a
band is exp(-kappa r) of the grid's few distinct separations, gathered. The numbers are
those of the whole-array form, bit for bit (the same draws in the same order, the same
cos/sin, exp, products and FFT per point). The phasors' sine and cosine are
:func:`fowtsim._numerics.trig.sincos`, which the compiler vectorises (within about an
ulp of the C library's: in a 600 s field at 0.05 s, one float32 value in 16 million
differs from the library's field, by one ulp; the rows' phasors took half the time).
"""

from __future__ import annotations

import logging
import threading
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy.fft import next_fast_len
from threadpoolctl import threadpool_limits

from fowtsim._numerics import njit
from fowtsim._numerics.lapack import cholesky_upper_in_place
from fowtsim._numerics.trig import sincos
from fowtsim.model.choices import TURBULENCE_CLASSES, TURBULENCE_PERIODS
from fowtsim.wind.field import WindField, WindFieldError

log = logging.getLogger(__name__)

# Bump when a change of this module changes the fields it generates: cached fields of the
# older generator are then never reused (fowtsim.cases.wind_cache).
# 2: the period rounded up to a 5-smooth number of steps (``TurbulenceSpec.period``);
# 3: the phasors' sine and cosine by fowtsim._numerics.trig.sincos (within an ulp of libm's)
GENERATOR_VERSION = 3



def iec_length_scale(hub_height: float) -> float:
    """Longitudinal turbulence scale parameter Lambda_1 [m] (IEC 61400-1 ed. 3, 6.3)."""
    return 0.7 * hub_height if hub_height <= 60.0 else 42.0


def ntm_sigma(mean_speed: float, turbulence_class: str) -> float:
    """Normal turbulence model: sigma_1 = I_ref (0.75 V_hub + 5.6) [m/s]."""
    if turbulence_class not in TURBULENCE_CLASSES:
        raise WindFieldError(f"turbulence class must be one of {', '.join(TURBULENCE_CLASSES)}, "
                             f"got {turbulence_class!r}")
    return TURBULENCE_CLASSES[turbulence_class] * (0.75 * mean_speed + 5.6)


def kaimal_spectrum(f: np.ndarray, sigma: float, length: float, mean_speed: float) -> np.ndarray:
    """One-sided Kaimal spectrum S(f) = 4 sigma^2 L / V / (1 + 6 f L / V)^(5/3) [m^2/s]."""
    f = np.asarray(f, float)
    return 4.0 * sigma**2 * length / mean_speed / (1.0 + 6.0 * f * length / mean_speed) ** (5.0 / 3.0)


def iec_coherence(f: np.ndarray, separation: float, mean_speed: float, coherence_scale: float) -> np.ndarray:
    """IEC exponential coherence of u between two points ``separation`` [m] apart."""
    f = np.asarray(f, float)
    return np.exp(-12.0 * np.sqrt((f * separation / mean_speed) ** 2
                                  + (0.12 * separation / coherence_scale) ** 2))


@dataclass(frozen=True)
class TurbulenceSpec:
    """What to generate. ``turbulence_intensity`` overrides the class when given.

    Defaults: the paper's grid (21 x 21 points over 260 x 260 m centred on the 150 m hub),
    class B, power-law shear 0.14 (the paper's offshore value). ``scaling = "hub"`` scales
    each component uniformly over the grid so that the hub point has exactly the target
    standard deviation (TurbSim's ScaleIEC = 1); ``"none"`` leaves the realisation as
    drawn (its hub variance then scatters around the target from seed to seed: with
    coherent points the random phases mix, e.g. +-10 % in sigma for 600 s).

    ``period``: the field repeats after :attr:`n_steps` steps. "smooth" (the default)
    rounds duration / dt up to the next even number whose half has no prime factor above 5,
    a length the inverse FFT does fast (TurbSim rounds its step count up to small primes
    likewise, the NWTC library's ``PSF``): the hour at dt = Tp / 200 becomes 55 296 steps
    (+0.6 %) instead of 54 964 = 4 x 7 x 13 x 151, whose transforms took five times as long.
    "exact" keeps duration / dt made even: generator version 1's realization (the same to
    float32 rounding but for about one value in 16 million, one ulp away: the phasors'
    sine and cosine are computed differently since version 3).
    """

    mean_speed: float
    duration: float
    dt: float = 0.05
    seed: int = 1
    turbulence_class: str = "B"
    turbulence_intensity: float | None = None
    hub_height: float = 150.0
    width: float = 260.0
    height: float = 260.0
    n_y: int = 21
    n_z: int = 21
    shear_exponent: float = 0.14
    kappa_tolerance: float = 0.005
    scaling: str = "hub"
    period: str = "smooth"

    def __post_init__(self) -> None:
        if not self.mean_speed > 0:
            raise WindFieldError(f"mean wind speed must be positive, got {self.mean_speed}")
        ti = self.turbulence_intensity
        if ti is not None and not 0 <= ti <= 1:
            raise WindFieldError(f"turbulence intensity must be within 0..1, got {ti}")
        if ti is None:
            ntm_sigma(self.mean_speed, self.turbulence_class)  # validates the class
        if not (self.duration > 0 and self.dt > 0 and self.duration >= 4 * self.dt):
            raise WindFieldError(f"duration {self.duration} s and dt {self.dt} s must be positive, "
                                 "with several steps")
        if self.scaling not in ("hub", "none"):
            raise WindFieldError(f"scaling must be 'hub' or 'none', got {self.scaling!r}")
        if self.period not in TURBULENCE_PERIODS:
            raise WindFieldError(f"period must be one of {', '.join(TURBULENCE_PERIODS)}, got {self.period!r}")
        if self.n_y < 1 or self.n_z < 1:
            raise WindFieldError("the grid needs at least one point in y and z")
        if self.hub_height - 0.5 * self.height <= 0:
            raise WindFieldError(f"a grid {self.height} m high centred at {self.hub_height} m "
                                 "reaches below the ground/sea surface")

    @property
    def sigma_u(self) -> float:
        if self.turbulence_intensity is not None:
            return self.turbulence_intensity * self.mean_speed
        return ntm_sigma(self.mean_speed, self.turbulence_class)

    @property
    def n_steps(self) -> int:
        """Time steps of the (periodic) field: duration / dt made even ("exact"), or the
        next even number at least as large whose half is 5-smooth ("smooth")."""
        nt = int(round(self.duration / self.dt))
        if self.period == "exact":
            return nt + nt % 2
        return 2 * next_fast_len((nt + 1) // 2, real=True)

    @property
    def coherence_scale(self) -> float:
        """L_c = 8.1 Lambda_1 [m] of the IEC coherence."""
        return 8.1 * iec_length_scale(self.hub_height)

    @property
    def grid(self) -> tuple[np.ndarray, np.ndarray]:
        y = np.linspace(-0.5 * self.width, 0.5 * self.width, self.n_y) if self.n_y > 1 else np.zeros(1)
        z = (np.linspace(self.hub_height - 0.5 * self.height, self.hub_height + 0.5 * self.height, self.n_z)
             if self.n_z > 1 else np.full(1, self.hub_height))
        return y, z


def target_spectra(spec: TurbulenceSpec) -> tuple[np.ndarray, tuple[np.ndarray, np.ndarray, np.ndarray]]:
    """The resolved frequencies f_m = m / (N dt), m = 1..N/2, and the u, v, w spectra the
    generator uses: IEC Kaimal, scaled so that they carry sigma_k^2 over these frequencies
    (the part of the variance the Kaimal spectrum puts below 1/T, about 13 % for 600 s at
    15 m/s, would otherwise be lost)."""
    nt = spec.n_steps
    f = np.arange(1, nt // 2 + 1) / (nt * spec.dt)
    df = 1.0 / (nt * spec.dt)
    lam = iec_length_scale(spec.hub_height)
    sigma1 = spec.sigma_u
    out = []
    for sigma, length in ((sigma1, 8.1 * lam), (0.8 * sigma1, 2.7 * lam), (0.5 * sigma1, 0.66 * lam)):
        s = kaimal_spectrum(f, sigma, length, spec.mean_speed)
        out.append(s * sigma**2 / (s.sum() * df))
    return f, (out[0], out[1], out[2])


def _bands(kappa: np.ndarray, tolerance: float) -> list[np.ndarray]:
    """Consecutive frequency indices grouped so that kappa varies by <= tolerance in each."""
    log_k = np.log(kappa)
    edges = np.floor((log_k - log_k[0]) / np.log1p(tolerance)).astype(np.int64)
    cuts = np.nonzero(np.diff(edges))[0] + 1
    return np.split(np.arange(kappa.size), cuts)


def _hub_neighbours(y: np.ndarray, z: np.ndarray, hub_height: float) -> tuple[int, int, float, int, int, float]:
    """The grid rows and columns around (y = 0, z = hub_height) and the bilinear weights."""

    def axis(c, x):
        if c.size == 1:
            return 0, 0, 0.0
        j = int(np.clip(np.searchsorted(c, x) - 1, 0, c.size - 2))
        return j, j + 1, (x - c[j]) / (c[j + 1] - c[j])

    z0, z1, wz = axis(z, hub_height)
    y0, y1, wy = axis(y, 0.0)
    return z0, z1, wz, y0, y1, wy


def _hub_series(rows: dict[int, np.ndarray], y: np.ndarray, z: np.ndarray, hub_height: float) -> np.ndarray:
    """The series (nt,) at (y = 0, z = hub_height), bilinear between grid points; ``rows``
    holds the (ny, nt) series of the grid rows around the hub."""
    z0, z1, wz, y0, y1, wy = _hub_neighbours(y, z, hub_height)
    return ((1 - wz) * ((1 - wy) * rows[z0][y0] + wy * rows[z0][y1])
            + wz * ((1 - wy) * rows[z1][y0] + wy * rows[z1][y1]))


_ROWS_PER_STORE = 3  # 3 -> 7 rows saved another 0.05 s of 0.3 for 48 MB more a worker
_TWO_PI = 2.0 * np.pi  # numpy's uniform(0, 2 pi) is 0 + (2 pi - 0) u: the same number


@njit(nogil=True)
def _unit_phasors(u, lo, hi, cos_out, sin_out):
    """cos and sin of theta = 2 pi u for the frequency rows lo..hi-1 of the draws."""
    for m in range(lo, hi):
        for p in range(u.shape[1]):
            sin_out[m - lo, p], cos_out[m - lo, p] = sincos(_TWO_PI * u[m, p])


@njit(nogil=True)
def _spectrum_of_row(u, amplitude, first, coherent, p0, spectrum):
    """The one-sided spectrum (ny, n_freq + 1) of the grid row of points p0..p0+ny-1:
    zero mean, the coherent frequencies (below ``first``) from ``coherent``, the rest
    amplitude e^{i theta} with the row's own draws."""
    n_freq = u.shape[0]
    ny = spectrum.shape[0]
    for j in range(ny):
        spectrum[j, 0] = 0.0
    for m in range(first):
        for j in range(ny):
            spectrum[j, m + 1] = coherent[m, p0 + j]
    # in blocks of frequencies, each point's run written in turn: the block's draws stay in
    # cache and each row of the spectrum is written in order (42 -> 35 ns a point and frequency)
    block = 64
    for m0 in range(first, n_freq, block):
        m1 = min(m0 + block, n_freq)
        for j in range(ny):
            for m in range(m0, m1):
                s, c = sincos(_TWO_PI * u[m, p0 + j])
                a = amplitude[m]
                spectrum[j, m + 1] = complex(c * a, s * a)


@njit(nogil=True)
def _store_rows(series, rows, scale, out, k, offset, add_offset):
    """out[:, rows[g], :, k] = scale * series[g].T, cast to the field's type, then
    + offset[rows[g]] (the mean wind, cast alike) when ``add_offset``: the numbers of the
    whole-array steps (scale, cast, add in the field's type) in one pass. Consecutive rows
    lie side by side in the field, so storing several per pass over time writes each time
    plane's memory once instead of once per row (0.8 -> 0.3 s an hour, three at a time)."""
    n_rows, ny, nt = series.shape
    for t in range(nt):
        for g in range(n_rows):
            iz = rows[g]
            for j in range(ny):
                v = series[g, j, t]
                if scale != 1.0:
                    v *= scale
                out[t, iz, j, k] = v
                if add_offset:
                    out[t, iz, j, k] += offset[iz]


@njit(nogil=True)
def _gather(values, which, out):
    """out[i, j] = values[which[i, j]] (``np.take``, without the GIL)."""
    for i in range(out.shape[0]):
        for j in range(out.shape[1]):
            out[i, j] = values[which[i, j]]


def _coherent_spectrum(u: np.ndarray, amplitude: np.ndarray, distance: np.ndarray, kappa: np.ndarray,
                       bands: list[np.ndarray], progress: Callable[[], None],
                       pool: ThreadPoolExecutor | None = None, n_workers: int = 1) -> np.ndarray:
    """The u spectrum at the coherent frequencies (n_coherent, n_pts): the phasors of each
    band of nearly equal kappa times that band's Cholesky factor of exp(-kappa r). With a
    pool the bands are dealt out to ``n_workers`` threads (each band's rows are its own:
    the same numbers)."""
    n_coherent = int(bands[-1][-1]) + 1
    n_pts = u.shape[1]
    coherent = np.empty((n_coherent, n_pts), complex)
    widest = max(b.size for b in bands)
    # a regular grid has few distinct distances (198 of 194 481 pairs for the paper's 21 x 21):
    # exp(-kappa r) of those, then gathered, is the same matrix for a thousandth of the exps
    separations, which = np.unique(distance, return_inverse=True)
    which = which.reshape(distance.shape)

    def bands_of(worker: int) -> None:
        cos_theta, sin_theta = np.empty((widest, n_pts)), np.empty((widest, n_pts))
        coherence_of = np.empty_like(separations)
        matrix = np.empty_like(distance)
        for band in bands[worker::n_workers]:
            lo, hi = int(band[0]), int(band[-1]) + 1  # consecutive frequencies
            k_mid = np.sqrt(kappa[lo] * kappa[hi - 1])
            np.multiply(separations, -k_mid, out=coherence_of)
            np.exp(coherence_of, out=coherence_of)
            _gather(coherence_of, which, matrix)
            # the matrix is symmetric: in its own memory, read as LAPACK's Fortran matrix, it
            # is the same matrix, so no copy before the factorisation
            factor_t = cholesky_upper_in_place(matrix)  # = L^T
            c, s = cos_theta[:hi - lo], sin_theta[:hi - lo]
            _unit_phasors(u, lo, hi, c, s)
            # two real products: a complex-by-real product would cast the factor to complex
            target_rows = coherent[lo:hi]
            np.multiply(c @ factor_t, amplitude[lo:hi, None], out=target_rows.real)
            np.multiply(s @ factor_t, amplitude[lo:hi, None], out=target_rows.imag)
            progress()

    # a 441 x 441 factor and product are too small for OpenBLAS's own threads (two of them
    # took 6.5 ms a factor against 2.7 on one on a host of 2026-12-16; the numbers are the
    # same): the bands' threads are ours, each factor on one
    with threadpool_limits(limits=1, user_api="blas"):
        _each(pool, [lambda w=w: bands_of(w) for w in range(n_workers if pool is not None else 1)])
    return coherent


def _each(pool: ThreadPoolExecutor | None, tasks: list[Callable[[], object]]) -> None:
    """Run the tasks, on the pool if there is one; an error in one is raised here."""
    if pool is None:
        for task in tasks:
            task()
        return
    for future in [pool.submit(task) for task in tasks]:
        future.result()


def generate_turbulence(spec: TurbulenceSpec, progress: Callable[[int, int], None] | None = None,
                        dtype=np.float32, threads: int = 1) -> WindField:
    """A periodic IEC Kaimal field (nt, nz, ny, 3) [m/s], mean profile included.

    The spectra are those of :func:`target_spectra` (the resolved frequencies carry the
    whole target variance); the hub point then has the requested turbulence intensity
    on average over seeds. ``progress(done, total)`` is called as the work proceeds.
    ``threads`` > 1 makes the coherent bands (factor, products) and the rows of points
    (spectrum, inverse FFT, store) on that many threads; the field is the same bit for bit.
    """
    if not (isinstance(threads, (int, np.integer)) and threads >= 1):
        raise WindFieldError(f"threads must be a positive whole number, got {threads!r}")
    y, z = spec.grid
    yy, zz = np.meshgrid(y, z)  # (nz, ny)
    points = np.column_stack([yy.ravel(), zz.ravel()])
    n_pts = points.shape[0]
    ny, nz = y.size, z.size
    nt = spec.n_steps
    n_freq = nt // 2
    df = 1.0 / (nt * spec.dt)
    f, spectra = target_spectra(spec)
    coherence_scale = spec.coherence_scale
    rng = np.random.default_rng(spec.seed)
    out = np.empty((nt, nz, ny, 3), dtype=dtype)
    diff = points[:, None, :] - points[None, :, :]
    distance = np.sqrt((diff**2).sum(axis=-1))
    min_sep = distance[distance > 0].min() if n_pts > 1 else np.inf
    kappa = 12.0 * np.sqrt((f / spec.mean_speed) ** 2 + (0.12 / coherence_scale) ** 2)
    coherent = np.exp(-kappa * min_sep) > 1e-9 if n_pts > 1 else np.zeros(n_freq, bool)
    n_coherent = int(np.count_nonzero(coherent))
    bands = _bands(kappa[:n_coherent], spec.kappa_tolerance) if n_coherent else []
    steps_done, steps_total = 0, len(bands) + 3

    counting = threading.Lock()  # the coherent bands count from several threads

    def step() -> None:
        nonlocal steps_done
        with counting:
            steps_done += 1
            if progress is not None and (steps_done % 20 == 0 or steps_done > len(bands)):
                progress(steps_done, steps_total)

    # the draws in the order of uniform(0, 2 pi, (n_freq, n_pts)) per component, one buffer
    draws = np.empty((n_freq, n_pts))
    hub_rows = np.array(sorted(set(_hub_neighbours(y, z, spec.hub_height)[:2])))
    hub_series = np.empty((hub_rows.size, ny, nt))
    # the other rows in groups of consecutive ones, stored together (_store_rows)
    others = np.setdiff1d(np.arange(nz), hub_rows)
    groups = [others[i:i + _ROWS_PER_STORE] for i in range(0, others.size, _ROWS_PER_STORE)]
    n_workers = max(1, min(int(threads), nz))
    # per worker: a row's spectrum and a group's series (about 12 MB a row for the paper's grid)
    scratch = [(np.empty((ny, n_freq + 1), complex), np.empty((_ROWS_PER_STORE, ny, nt)))
               for _ in range(n_workers)]
    no_coherence = np.empty((0, n_pts), complex)
    # the power-law mean of each row, added to u as each row is stored
    mean_wind = (spec.mean_speed * (z / spec.hub_height) ** spec.shear_exponent).astype(dtype)
    pool = ThreadPoolExecutor(n_workers) if n_workers > 1 else None
    try:
        for k in range(3):
            amplitude = np.sqrt(2.0 * spectra[k] * df)
            rng.random(out=draws)
            if k == 0 and n_coherent:
                log.info("u: %d of %d frequencies coherent, %d Cholesky factors", n_coherent, n_freq, len(bands))
                coherent_part = _coherent_spectrum(draws, amplitude, distance, kappa, bands, step, pool, n_workers)
                first = n_coherent
            else:
                coherent_part, first = no_coherence, 0

            def series_of_row(iz: int, spectrum: np.ndarray, series: np.ndarray) -> np.ndarray:
                _spectrum_of_row(draws, amplitude, first, coherent_part, iz * ny, spectrum)
                np.fft.irfft(spectrum, n=nt, axis=-1, out=series)
                series *= nt / 2.0  # Re sum_m A_m e^{2 pi i m n / N}
                return series

            def store(rows: np.ndarray, series: np.ndarray, scale: float) -> None:
                _store_rows(series, rows, scale, out, k, mean_wind, k == 0)

            def groups_of(worker: int, scale: float) -> None:
                spectrum, series = scratch[worker]
                for rows in groups[worker::n_workers]:  # the groups dealt out in turn
                    for g, iz in enumerate(rows):
                        series_of_row(iz, spectrum, series[g])
                    store(rows, series[:rows.size], scale)

            # the rows around the hub first: its standard deviation scales the whole component
            _each(pool, [lambda i=i, iz=iz: series_of_row(iz, scratch[i % n_workers][0], hub_series[i])
                         for i, iz in enumerate(hub_rows)])
            scale = 1.0
            if spec.scaling == "hub":
                hub = _hub_series(dict(zip(hub_rows.tolist(), hub_series)), y, z, spec.hub_height)
                target = np.sqrt(spectra[k].sum() * df)
                if hub.std() > 0:
                    scale = target / hub.std()
            store(hub_rows, hub_series, scale)
            _each(pool, [lambda w=w: groups_of(w, scale) for w in range(n_workers)])
            step()
    finally:
        if pool is not None:
            pool.shutdown()
    return WindField(y=y, z=z, dt=spec.dt, u=out, propagation_speed=spec.mean_speed, periodic=True)
