"""Stability map of the coupled floating turbine: the damping ratio of the platform-pitch
mode with the rotor running and the controller in the loop, over mean wind speed and
control strategy (and optionally one controller parameter), from coupled free decays.

Each point is a floating-turbine case in still water and steady uniform wind that starts
from the static equilibrium under the steady rotor loads, pitched by ``offset``; the
damping ratio comes from the logarithmic decrement of the pitch peaks over the first
cycles, after the slow surge-coupled drift is removed by a moving mean over the
platform's own pitch period (a free decay without the rotor). Strongly damped points
(zeta above about 0.15) have too few clear peaks for a precise ratio: read them as
"well damped". A negative ratio is a growing oscillation: the negative aerodynamic damping of
the paper's Section 4.2.1. The cases run through the sweep runner (Dask, resume).
"""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

import numpy as np
import xarray as xr

from fowtsim.cases.sweep import Sweep, SweepCase, expand_sweep, run_sweep
from fowtsim.io.tables import write_csv
from fowtsim.post.decay import decay_period_damping

def stability_cases(strategies: Sequence[str], wind_speeds: Sequence[float], *, parameter: str | None = None,
                    values: Sequence[float] = (), offset_deg: float = 2.0, duration: float = 400.0,
                    dt: float = 0.1, mass: str = "paper-table1", platform: str = "VolturnUS-S",
                    turbine: str = "IEA-15-240-RWT", rotor: tuple[int, int] = (50, 36),
                    name: str = "stability", dofs: Sequence[str] | None = None,
                    fixed: dict | None = None) -> list[SweepCase]:
    """The coupled free-decay cases of a map (validated); ``dofs``: the platform DOFs that
    move (default all six; holding roll shows whether a mode is pitch alone); ``fixed``:
    strategy parameters held at one value in every case (``control.parameters``)."""
    base = {"kind": "floating-turbine", "turbine": turbine, "platform": platform, "mass": mass,
            "duration": duration, "dt": dt, "rotor": {"n_radial": rotor[0], "n_azimuth": rotor[1]},
            "waves": {"kind": "still"}, "wind": {"kind": "steady", "mean": 12.0, "shear": 0.0},
            "initial": {"pitch": offset_deg}, "output": {"plots": False}}
    if dofs is not None:
        base["dofs"] = list(dofs)
    if fixed:
        base["control"] = {"parameters": dict(fixed)}
    matrix: dict[str, list] = {"control.strategy": list(strategies), "wind.mean": [float(v) for v in wind_speeds]}
    if parameter is not None:
        matrix[f"control.parameters.{parameter}"] = [float(v) for v in values]
    return expand_sweep(Sweep(kind="sweep", name=name, base=base, matrix=matrix))


def platform_pitch_period(case) -> float:
    """The pitch period [s] of the case's platform in still water without the rotor (a
    free decay): the window of the moving mean that removes the surge-coupled drift."""
    from fowtsim.cases.platform_runs import build_platform
    from fowtsim.sim.drivers import free_decay

    platform, mass = build_platform(case)
    _, result = free_decay(platform, "pitch", 2.0, duration=300.0, dt=0.1, mass=mass)
    return float(result["period_s"])


def pitch_damping(ds: xr.Dataset, period: float, cycles: int = 5) -> tuple[float, float]:
    """(period [s], damping ratio [-]) of the pitch oscillation of a coupled decay; the
    drift is removed by a moving mean over ``period`` (the platform's pitch period)."""
    t = ds.time.values
    x = ds.PtfmPitch.values
    dt = t[1] - t[0]
    n = max(int(round(period / dt)), 1)
    kernel = np.ones(n) / n
    trend = np.convolve(np.pad(x, (n // 2, n - 1 - n // 2), mode="edge"), kernel, mode="valid")
    period, zeta, _ = decay_period_damping(t, x - trend, 0.0, max_cycles=cycles)
    return period, zeta


def stability_map(cases: list[SweepCase], out_dir: str | Path, *, workers: int = 2, serial: bool = False,
                  parameter: str | None = None, plots: bool = True, progress=None) -> dict:
    """Run (or resume) the cases and write ``stability_map.csv`` (strategy, wind speed,
    parameter value, pitch period and damping ratio) and ``stability_map.png``."""
    out = Path(out_dir)
    result = run_sweep(cases, out, workers=workers, serial=serial, progress=progress)
    window = platform_pitch_period(cases[0].case)
    rows: dict[str, list] = {"strategy": [], "wind_speed": [], "parameter": [], "value": [], "period_s": [],
                             "damping_ratio": [], "status": []}
    key = f"control.parameters.{parameter}" if parameter else None
    for c in cases:
        rows["strategy"].append(c.values["control.strategy"])
        rows["wind_speed"].append(c.values["wind.mean"])
        rows["parameter"].append(parameter or "")
        rows["value"].append(c.values.get(key, float("nan")) if key else float("nan"))
        path = out / f"{c.name}.nc"
        partial = out / f"{c.name}_failed.nc"
        if path.is_file() or partial.is_file():
            # a run that went unstable still shows the growth rate up to the failure
            with xr.open_dataset(path if path.is_file() else partial) as ds:
                period, zeta = pitch_damping(ds.load(), window)
            rows["period_s"].append(period)
            rows["damping_ratio"].append(zeta)
            rows["status"].append("ok" if path.is_file() else result.failed.get(c.name, "unstable"))
        else:
            rows["period_s"].append(float("nan"))
            rows["damping_ratio"].append(float("nan"))
            rows["status"].append(result.failed.get(c.name, "failed (see its _failed.json)"))
    files = [write_csv(rows, out / "stability_map.csv")]
    if plots:
        from fowtsim.plots.stability import plot_stability_map

        files.append(plot_stability_map(rows, out / "stability_map.png"))
    return {"table": rows, "files": files, "sweep": result}
