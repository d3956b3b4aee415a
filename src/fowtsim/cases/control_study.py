"""Controller set-up for a turbine: the steady schedule, the gains and Fig. 12."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fowtsim.aero.operating_points import OperatingSchedule
from fowtsim.aero.rotor import RotorDisk
from fowtsim.aero.steady import SteadyRotor
from fowtsim.control.schedule import CONSTANT_K_BETA, ControlSchedule
from fowtsim.io.tables import write_csv
from fowtsim.model.turbine import Turbine


def control_schedule(turbine: Turbine, n_radial: int = 50, n_azimuth: int = 36,
                     pitch_tuning=(0.04, 1.0), torque_tuning=(0.08, 1.0),
                     wind_speeds: np.ndarray | None = None,
                     blade_geometry: str = "straight") -> tuple[ControlSchedule, OperatingSchedule, RotorDisk]:
    """The controller schedule of ``turbine`` from its steady BEMT operating points
    (``blade_geometry``: ``straight`` or ``curved``, :class:`RotorDisk`).

    The default table is every 0.5 m/s from cut-in to cut-out, and every 0.05 m/s over the
    2 m/s above rated, where the gains change fastest (k_beta's transition, Eq. 29)."""
    disk = RotorDisk.from_rotor(turbine.rotor, n_radial, n_azimuth, geometry=blade_geometry)
    schedule = OperatingSchedule(turbine, SteadyRotor(disk))
    lim = turbine.limits
    if wind_speeds is None:
        coarse = np.arange(lim.cut_in_wind_speed, lim.cut_out_wind_speed + 1e-9, 0.5)
        near_rated = schedule.rated_wind_speed + np.arange(0.05, 2.0 + 1e-9, 0.05)
        wind_speeds = np.unique(np.concatenate([coarse, near_rated[near_rated < lim.cut_out_wind_speed]]))
    points = schedule.table(wind_speeds)
    cs = ControlSchedule.from_points(turbine, points, schedule.rated_wind_speed,
                                     pitch_tuning=pitch_tuning, torque_tuning=torque_tuning)
    return cs, schedule, disk


def gain_study(turbine: Turbine, out_dir: str | Path, plots: bool = True, **kwargs) -> list[Path]:
    """Write ``control_gains.csv`` and ``fig12_gains.png``."""
    cs, _, _ = control_schedule(turbine, **kwargs)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    files = [write_csv(cs.columns(), out / "control_gains.csv")]
    if plots:
        from fowtsim.plots.control import plot_gains

        files.append(plot_gains(cs.columns(), cs.rated_wind_speed, np.rad2deg(CONSTANT_K_BETA),
                                out / "fig12_gains.png"))
    return files
