"""The steady-state study of the bottom-fixed turbine (paper Section 4.1.1): operating
points with sensitivities, Cp/Ct/Cq surfaces and Figs. 7-9, written to a folder."""

from __future__ import annotations

import logging
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from scipy.interpolate import RegularGridInterpolator

from fowtsim.aero.operating_points import OperatingSchedule, operating_point_columns
from fowtsim.aero.rotor import RotorDisk
from fowtsim.aero.steady import SteadyRotor, performance_surfaces
from fowtsim.io.rosco_tables import read_rotor_performance
from fowtsim.io.results import write_results
from fowtsim.io.tables import write_csv
from fowtsim.model.turbine import Turbine

log = logging.getLogger(__name__)

SURFACE_TSR = np.arange(2.0, 22.01, 0.5)
SURFACE_PITCH_DEG = np.arange(-5.0, 30.01, 1.0)


@dataclass
class SteadyStudy:
    """What the steady study produced: the columns of the table, the surfaces and files."""

    columns: dict
    surfaces: object
    rated_wind_speed: float
    files: list[Path]


def reference_coefficients(table_path: Path, columns: dict) -> dict:
    """Cp and Ct of a ROSCO performance table at the (TSR, pitch) of each operating point."""
    table = read_rotor_performance(table_path)
    pts = np.column_stack([columns["tsr"], columns["pitch_deg"]])
    ok = ((pts[:, 0] >= table.tsr[0]) & (pts[:, 0] <= table.tsr[-1])
          & (pts[:, 1] >= table.pitch_deg[0]) & (pts[:, 1] <= table.pitch_deg[-1]))
    out = {"wind_speed": np.asarray(columns["wind_speed"], float)[ok]}
    for key, data in (("cp", table.cp), ("ct", table.ct)):
        interp = RegularGridInterpolator((table.tsr, table.pitch_deg), data, method="linear")
        out[key] = interp(pts[ok])
    return out


def steady_study(turbine: Turbine, out_dir: str | Path | None = None, n_radial: int = 50,
                 n_azimuth: int = 36, shear_exponent: float = 0.0,
                 wind_speeds: np.ndarray | None = None, plots: bool = True,
                 reference_table: Path | None = None) -> SteadyStudy:
    """Operating points (3-25 m/s and rated), Cp/Ct/Cq surfaces and figures.

    Files written to ``out_dir`` (when given): ``operating_points.csv``,
    ``performance_surfaces.nc`` and, with ``plots``, ``fig7_operating_points.png``,
    ``fig8_performance_surfaces.png``, ``fig9_cp_ct.png``. Each file is written
    atomically, so an interrupted run leaves earlier results intact.
    """
    disk = RotorDisk.from_rotor(turbine.rotor, n_radial, n_azimuth)
    steady = SteadyRotor(disk, shear_exponent)
    schedule = OperatingSchedule(turbine, steady)
    lim = turbine.limits
    if wind_speeds is None:
        wind_speeds = np.arange(lim.cut_in_wind_speed, lim.cut_out_wind_speed + 1e-9, 0.5)
    points = schedule.table(wind_speeds)
    columns = operating_point_columns(points)
    surfaces = performance_surfaces(disk, SURFACE_TSR, SURFACE_PITCH_DEG,
                                    shear_exponent=shear_exponent)
    surfaces.attrs.update(turbine=turbine.name, source=str(turbine.source))
    files: list[Path] = []
    if out_dir is not None:
        out = Path(out_dir)
        out.mkdir(parents=True, exist_ok=True)
        files.append(write_csv(columns, out / "operating_points.csv"))
        write_results(surfaces, out / "performance_surfaces.nc")
        files.append(out / "performance_surfaces.nc")
        if plots:
            from fowtsim.plots.steady import (plot_coefficients, plot_operating_points,
                                              plot_performance_surfaces)

            files.append(plot_operating_points(columns, out / "fig7_operating_points.png",
                                               f"{turbine.name}: steady-state operating points"))
            files.append(plot_performance_surfaces(SURFACE_TSR, SURFACE_PITCH_DEG,
                                                   surfaces.cp.values, surfaces.ct.values,
                                                   columns, out / "fig8_performance_surfaces.png"))
            reference = None
            if reference_table is not None:
                reference = reference_coefficients(reference_table, columns)
            files.append(plot_coefficients(columns, out / "fig9_cp_ct.png", reference,
                                           "ROSCO Cp_Ct_Cq table (its own BEM, shear 0.2) on this schedule"))
    return SteadyStudy(columns=columns, surfaces=surfaces,
                       rated_wind_speed=schedule.rated_wind_speed, files=files)
