"""Summary statistics of result channels."""

from __future__ import annotations

import numpy as np
import xarray as xr


def channel_statistics(ds: xr.Dataset, start: float = 0.0) -> dict[str, list]:
    """Mean, standard deviation, minimum and maximum of every time channel from ``start`` [s].

    Returns columns ``channel``, ``units``, ``mean``, ``std``, ``min``, ``max``.
    """
    window = ds.sel(time=slice(start, None))
    cols: dict[str, list] = {k: [] for k in ("channel", "units", "mean", "std", "min", "max")}
    for name, var in window.data_vars.items():
        if var.dims != ("time",):
            continue
        x = np.asarray(var.values, float)
        cols["channel"].append(name)
        cols["units"].append(var.attrs.get("units", ""))
        for key, fn in (("mean", np.nanmean), ("std", np.nanstd), ("min", np.nanmin), ("max", np.nanmax)):
            cols[key].append(float(fn(x)) if x.size else float("nan"))
    return cols
