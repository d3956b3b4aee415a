"""The linear frequency-domain response (RAO) from the same database as the time domain:
[-omega^2 (M + A(omega)) + i omega (B(omega) + B_lin) + C] xi = X(omega) (e^{+i omega t})."""

from __future__ import annotations

import numpy as np

from fowtsim.model.platform import HydroDatabase


def _interp_matrix(omega: np.ndarray, grid: np.ndarray, data: np.ndarray) -> np.ndarray:
    out = np.empty((omega.size, 6, 6))
    for i in range(6):
        for j in range(6):
            out[:, i, j] = np.interp(omega, grid, data[:, i, j])
    return out


def response_amplitude_operator(hydro: HydroDatabase, mass_matrix: np.ndarray, stiffness: np.ndarray,
                                omega: np.ndarray, heading: float = 0.0,
                                linear_damping: np.ndarray | None = None) -> np.ndarray:
    """Complex motion per unit wave amplitude, shape (n_omega, 6) [m/m, rad/m].

    ``stiffness`` is the total linear restoring (hydrostatics + weight + mooring + extra).
    """
    omega = np.atleast_1d(np.asarray(omega, float))
    a = _interp_matrix(omega, hydro.omega, hydro.added_mass)
    b = _interp_matrix(omega, hydro.omega, hydro.radiation_damping)
    if linear_damping is not None:
        b = b + linear_damping[None]
    x_db = hydro.excitation_at_heading(heading)
    x = np.stack([np.interp(omega, hydro.omega, x_db[:, d].real)
                  + 1j * np.interp(omega, hydro.omega, x_db[:, d].imag) for d in range(6)], axis=1)
    out = np.empty((omega.size, 6), complex)
    for k, w in enumerate(omega):
        z = -w**2 * (mass_matrix + a[k]) + 1j * w * b[k] + stiffness
        out[k] = np.linalg.solve(z, x[k])
    return out
