"""Summary statistics of result channels: mean, std, extremes with their times, and the
damage-equivalent load of the structural load channels (:mod:`fowtsim.post.fatigue`)."""

from __future__ import annotations

import numpy as np
import xarray as xr

from fowtsim.post.fatigue import damage_equivalent_load, extreme, wohler_exponent

STATISTICS_COLUMNS = ("channel", "units", "mean", "std", "min", "max", "time_of_min", "time_of_max", "del",
                      "wohler_m")


def channel_statistics(ds: xr.Dataset, start: float = 0.0) -> dict[str, list]:
    """Statistics of every time channel from ``start`` [s]: mean, standard deviation,
    minimum and maximum and their times, and for a structural load channel its short-term
    damage-equivalent load (1 Hz equivalent over the window, Wöhler exponent
    ``wohler_m`` by material; NaN for other channels). A channel with no finite value
    (``WindOp`` of a controller that has no operating point) gets NaN throughout.

    Returns the columns of :data:`STATISTICS_COLUMNS`.
    """
    window = ds.sel(time=slice(start, None))
    t = np.asarray(window.time.values, float)
    duration = float(t[-1] - t[0]) if t.size > 1 else 0.0
    cols: dict[str, list] = {k: [] for k in STATISTICS_COLUMNS}
    for name, var in window.data_vars.items():
        if var.dims != ("time",):
            continue
        x = np.asarray(var.values, float)
        finite = np.isfinite(x)
        cols["channel"].append(name)
        cols["units"].append(var.attrs.get("units", ""))
        cols["mean"].append(float(np.mean(x[finite])) if finite.any() else float("nan"))
        cols["std"].append(float(np.std(x[finite])) if finite.any() else float("nan"))
        ext = extreme(t, x)
        for key in ("min", "max", "time_of_min", "time_of_max"):
            cols[key].append(ext[key])
        m = wohler_exponent(name)
        cols["wohler_m"].append(float("nan") if m is None else m)
        cols["del"].append(damage_equivalent_load(x, m, duration) if m is not None and duration > 0 else float("nan"))
    return cols
