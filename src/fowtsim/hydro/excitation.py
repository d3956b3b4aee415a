"""First-order wave excitation at the instantaneous platform position (Eq. 2, F_exci:
the paper's nonlinear extension of the linear Cummins model).

F_d(t) = sum_j a_j Re{X_d(omega_j) e^{i (omega_j t - k_j (x cos b + y sin b) + phi_j)}},
where (x, y) is the platform's instantaneous horizontal position; X comes from the
database at the wave heading b (WAMIT's e^{+i omega t} convention).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from fowtsim._numerics import njit
from fowtsim._numerics.trig import sincos
from fowtsim.model.platform import HydroDatabase
from fowtsim.waves.realisation import WaveRealisation


@dataclass(frozen=True, eq=False)
class ExcitationComponents:
    """Per-component coefficients packed for :func:`excitation_force`."""

    omega: np.ndarray
    kx: np.ndarray
    ky: np.ndarray
    phase: np.ndarray
    coeff_re: np.ndarray  # (6, nc): a_j Re X_d(omega_j)
    coeff_im: np.ndarray

    @staticmethod
    def build(hydro: HydroDatabase, waves: WaveRealisation) -> ExcitationComponents:
        x = hydro.excitation_at_heading(waves.heading)  # (nw, 6)
        nc = waves.n_components
        coeff = np.zeros((6, nc), complex)
        # interpolate real and imaginary parts in omega; zero outside the database
        for d in range(6):
            re = np.interp(waves.omega, hydro.omega, x[:, d].real, left=0.0, right=0.0)
            im = np.interp(waves.omega, hydro.omega, x[:, d].imag, left=0.0, right=0.0)
            coeff[d] = waves.amplitude * (re + 1j * im)
        return ExcitationComponents(
            omega=waves.omega.copy(), kx=waves.wave_number * np.cos(waves.heading),
            ky=waves.wave_number * np.sin(waves.heading), phase=waves.phase.copy(),
            coeff_re=np.ascontiguousarray(coeff.real), coeff_im=np.ascontiguousarray(coeff.imag))


@njit
def excitation_force(t, x, y, omega, kx, ky, phase, coeff_re, coeff_im, scale, out):
    """Add ``scale`` times the excitation at time t and platform position (x, y) to
    ``out`` (6,); ``scale`` < 1 while the waves are ramped in."""
    n = omega.size
    sin_theta = np.empty(n)
    cos_theta = np.empty(n)
    # the phases' sines and cosines first, in a loop the compiler vectorises (a thousand
    # components: the C library's sin and cos, one call each, were two thirds of a
    # platform step); then the sums, component by component in order
    for j in range(n):
        sin_theta[j], cos_theta[j] = sincos(omega[j] * t - kx[j] * x - ky[j] * y + phase[j])
    f0 = f1 = f2 = f3 = f4 = f5 = 0.0
    for j in range(n):
        c = cos_theta[j]
        s = sin_theta[j]
        f0 += coeff_re[0, j] * c - coeff_im[0, j] * s
        f1 += coeff_re[1, j] * c - coeff_im[1, j] * s
        f2 += coeff_re[2, j] * c - coeff_im[2, j] * s
        f3 += coeff_re[3, j] * c - coeff_im[3, j] * s
        f4 += coeff_re[4, j] * c - coeff_im[4, j] * s
        f5 += coeff_re[5, j] * c - coeff_im[5, j] * s
    out[0] += scale * f0
    out[1] += scale * f1
    out[2] += scale * f2
    out[3] += scale * f3
    out[4] += scale * f4
    out[5] += scale * f5
