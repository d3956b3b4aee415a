"""Aerofoil polars tabulated per radial station on one uniform angle-of-attack grid.

The BEMT kernel looks a coefficient up in O(1): station ``i`` is a row, the angle of
attack gives the column directly. Spanwise interpolation between the aerofoils of a
blade is done here, once, not in the time loop.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from fowtsim._numerics import uniform_grid
from fowtsim.model.rotor import Airfoil, Blade

DEFAULT_ALPHA_STEP_DEG = 0.25


class StationPolars(NamedTuple):
    """One station's polars as the BEMT kernel reads them (:meth:`PolarTable.station`)."""

    cl: np.ndarray     # (n_station, n_alpha) lift coefficients of every station [-]
    cd: np.ndarray     # (n_station, n_alpha) drag coefficients [-]
    row: int           # this station's row
    alpha0: float      # first angle of the grid [rad]
    inv_dalpha: float  # inverse grid step [1/rad]


@dataclass(frozen=True)
class PolarTable:
    """Lift and drag per station on ``alpha = alpha0 + k * dalpha`` over -pi..pi [rad].

    Attributes
    ----------
    alpha0 : float
        First angle of the grid [rad] (-pi).
    inv_dalpha : float
        Inverse grid step [1/rad].
    cl, cd : array (n_station, n_alpha)
    """

    alpha0: float
    inv_dalpha: float
    cl: np.ndarray
    cd: np.ndarray

    def station(self, row: int) -> StationPolars:
        return StationPolars(self.cl, self.cd, int(row), float(self.alpha0), float(self.inv_dalpha))

    @property
    def alpha(self) -> np.ndarray:
        """The angle-of-attack grid [rad]."""
        return self.alpha0 + np.arange(self.cl.shape[1]) / self.inv_dalpha


def _on_grid(airfoil: Airfoil, alpha_deg: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    return (np.interp(alpha_deg, airfoil.alpha_deg, airfoil.cl),
            np.interp(alpha_deg, airfoil.alpha_deg, airfoil.cd))


def tabulate_polars(blade: Blade, span: np.ndarray,
                    step_deg: float = DEFAULT_ALPHA_STEP_DEG) -> PolarTable:
    """Tabulate the blade's polars at the span positions ``span`` [m].

    Between two aerofoil positions the coefficients are interpolated linearly in span
    (the usual blending of neighbouring tables; AeroDyn decks give one table per node,
    so for them this is interpolation between adjacent nodes).
    """
    alpha_deg = uniform_grid(-180.0, 180.0, step_deg)
    per_airfoil = [_on_grid(a, alpha_deg) for a in blade.airfoils]
    cl_af = np.array([c[0] for c in per_airfoil])
    cd_af = np.array([c[1] for c in per_airfoil])
    pos = blade.airfoil_span
    cl = np.empty((span.size, alpha_deg.size))
    cd = np.empty_like(cl)
    for i, s in enumerate(np.asarray(span, float)):
        k = int(np.clip(np.searchsorted(pos, s, side="right") - 1, 0, pos.size - 1))
        if k == pos.size - 1 or pos[k + 1] == pos[k]:
            w = 0.0
        else:
            w = float(np.clip((s - pos[k]) / (pos[k + 1] - pos[k]), 0.0, 1.0))
        k1 = min(k + 1, pos.size - 1)
        cl[i] = (1 - w) * cl_af[k] + w * cl_af[k1]
        cd[i] = (1 - w) * cd_af[k] + w * cd_af[k1]
    return PolarTable(alpha0=-np.pi, inv_dalpha=1.0 / np.deg2rad(step_deg), cl=cl, cd=cd)
