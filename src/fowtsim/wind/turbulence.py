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
"""

from __future__ import annotations

import logging
from dataclasses import dataclass
from typing import Callable

import numpy as np
from scipy.linalg import cholesky
from threadpoolctl import threadpool_limits

from fowtsim.wind.field import WindField, WindFieldError
from fowtsim.model.choices import TURBULENCE_CLASSES

log = logging.getLogger(__name__)

# Bump when a change of this module changes the fields it generates: cached fields of the
# older generator are then never reused (fowtsim.cases.wind_cache).
GENERATOR_VERSION = 1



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
        """Time steps of the (periodic) field: duration / dt, rounded up to an even number."""
        nt = int(round(self.duration / self.dt))
        return nt + nt % 2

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


def _hub_series(series: np.ndarray, y: np.ndarray, z: np.ndarray, hub_height: float) -> np.ndarray:
    """The series (nt,) at (y = 0, z = hub_height), bilinear between grid points."""
    grid = series.reshape(series.shape[0], z.size, y.size)

    def axis(c, x):
        if c.size == 1:
            return 0, 0, 0.0
        j = int(np.clip(np.searchsorted(c, x) - 1, 0, c.size - 2))
        return j, j + 1, (x - c[j]) / (c[j + 1] - c[j])

    z0, z1, wz = axis(z, hub_height)
    y0, y1, wy = axis(y, 0.0)
    return ((1 - wz) * ((1 - wy) * grid[:, z0, y0] + wy * grid[:, z0, y1])
            + wz * ((1 - wy) * grid[:, z1, y0] + wy * grid[:, z1, y1]))


def generate_turbulence(spec: TurbulenceSpec, progress: Callable[[int, int], None] | None = None,
                        dtype=np.float32) -> WindField:
    """A periodic IEC Kaimal field (nt, nz, ny, 3) [m/s], mean profile included.

    The spectra are those of :func:`target_spectra` (the resolved frequencies carry the
    whole target variance); the hub point then has the requested turbulence intensity
    on average over seeds. ``progress(done, total)`` is called as the work proceeds.
    """
    y, z = spec.grid
    yy, zz = np.meshgrid(y, z)  # (nz, ny)
    points = np.column_stack([yy.ravel(), zz.ravel()])
    n_pts = points.shape[0]
    nt = spec.n_steps
    n_freq = nt // 2
    df = 1.0 / (nt * spec.dt)
    f, spectra = target_spectra(spec)
    coherence_scale = spec.coherence_scale
    rng = np.random.default_rng(spec.seed)
    out = np.empty((nt, spec.n_z, spec.n_y, 3), dtype=dtype)
    diff = points[:, None, :] - points[None, :, :]
    distance = np.sqrt((diff**2).sum(axis=-1))
    min_sep = distance[distance > 0].min() if n_pts > 1 else np.inf
    kappa = 12.0 * np.sqrt((f / spec.mean_speed) ** 2 + (0.12 / coherence_scale) ** 2)
    coherent = np.exp(-kappa * min_sep) > 1e-9 if n_pts > 1 else np.zeros(n_freq, bool)
    n_coherent = int(np.count_nonzero(coherent))
    bands = _bands(kappa[:n_coherent], spec.kappa_tolerance) if n_coherent else []
    steps_done, steps_total = 0, len(bands) + 3

    for k in range(3):
        amplitude = np.sqrt(2.0 * spectra[k] * df)
        # the unit phasors e^{i theta} as their real and imaginary parts: np.exp(1j theta)
        # gives these same numbers, at twice the time and a complex temporary
        theta = rng.uniform(0.0, 2 * np.pi, (n_freq, n_pts))
        cos_theta, sin_theta = np.cos(theta), np.sin(theta)
        del theta
        spectrum = np.zeros((n_freq + 1, n_pts), complex)
        if k == 0 and n_pts > 1:
            log.info("u: %d of %d frequencies coherent, %d Cholesky factors", n_coherent, n_freq, len(bands))
            matrix = np.empty_like(distance)
            # a 441 x 441 factor and product are too small for threads: OpenBLAS's own
            # (two here) took 6.5 ms a factor against 2.7 on one; the numbers are the same
            blas = threadpool_limits(limits=1, user_api="blas")
            for band in bands:
                lo, hi = int(band[0]), int(band[-1]) + 1  # consecutive frequencies: slices, not copies
                k_mid = np.sqrt(kappa[lo] * kappa[hi - 1])
                np.multiply(distance, -k_mid, out=matrix)
                np.exp(matrix, out=matrix)
                # the matrix is symmetric, so its transpose (a Fortran-ordered view) is the same
                # matrix in LAPACK's own layout: no copy before the factorisation
                factor_t = cholesky(matrix.T, lower=False, overwrite_a=True, check_finite=False)  # = L^T
                # two real products: a complex-by-real product would cast the factor to complex
                target_rows = spectrum[lo + 1:hi + 1]
                np.multiply(cos_theta[lo:hi] @ factor_t, amplitude[lo:hi, None], out=target_rows.real)
                np.multiply(sin_theta[lo:hi] @ factor_t, amplitude[lo:hi, None], out=target_rows.imag)
                steps_done += 1
                if progress is not None and steps_done % 20 == 0:
                    progress(steps_done, steps_total)
            blas.restore_original_limits()
            first = n_coherent  # the incoherent rest
        else:
            first = 0
        np.multiply(cos_theta[first:], amplitude[first:, None], out=spectrum.real[first + 1:])
        np.multiply(sin_theta[first:], amplitude[first:, None], out=spectrum.imag[first + 1:])
        del cos_theta, sin_theta
        series = np.fft.irfft(spectrum, n=nt, axis=0)
        del spectrum
        series *= nt / 2.0  # Re sum_m A_m e^{2 pi i m n / N}
        if spec.scaling == "hub":
            hub = _hub_series(series, y, z, spec.hub_height)
            target = np.sqrt(spectra[k].sum() * df)
            if hub.std() > 0:
                series *= target / hub.std()
        out[..., k] = series.reshape(nt, spec.n_z, spec.n_y)
        del series
        steps_done += 1
        if progress is not None:
            progress(steps_done, steps_total)
    profile = spec.mean_speed * (z / spec.hub_height) ** spec.shear_exponent
    out[..., 0] += profile[None, :, None].astype(dtype)
    return WindField(y=y, z=z, dt=spec.dt, u=out, propagation_speed=spec.mean_speed, periodic=True)
