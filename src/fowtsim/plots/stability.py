"""The stability map: damping ratio of the platform-pitch mode against mean wind speed,
one line per strategy, or a map over wind speed and a controller parameter."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import numpy as np

from fowtsim.plots._mpl import pyplot, save_figure


def plot_stability_map(rows: Mapping[str, list], path: str | Path) -> Path:
    plt = pyplot()
    strategies = list(dict.fromkeys(rows["strategy"]))
    v = np.asarray(rows["wind_speed"], float)
    zeta = np.asarray(rows["damping_ratio"], float)
    values = np.asarray(rows["value"], float)
    if not np.all(np.isnan(values)):
        fig, axes = plt.subplots(1, len(strategies), figsize=(5 * len(strategies), 4.2), squeeze=False)
        lim = max(float(np.nanmax(np.abs(zeta))) if np.any(np.isfinite(zeta)) else 0.01, 1e-3)
        for ax, name in zip(axes[0], strategies):
            sel = np.array([s == name for s in rows["strategy"]])
            xs, ys = np.unique(v[sel]), np.unique(values[sel])
            grid = np.full((ys.size, xs.size), np.nan)
            for x, y, z in zip(v[sel], values[sel], zeta[sel]):
                grid[np.searchsorted(ys, y), np.searchsorted(xs, x)] = z
            mesh = ax.pcolormesh(xs, ys, grid, cmap="RdBu", vmin=-lim, vmax=lim, shading="nearest")
            if xs.size > 1 and ys.size > 1 and np.any(np.isfinite(grid)):
                ax.contour(xs, ys, grid, levels=[0.0], colors="k", linewidths=1.0)
            ax.set_title(name)
            ax.set_xlabel("mean wind speed [m/s]")
            ax.set_ylabel(rows["parameter"][0])
        fig.colorbar(mesh, ax=axes[0].tolist(), label="pitch damping ratio [-]")
    else:
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for name in strategies:
            sel = np.array([s == name for s in rows["strategy"]])
            order = np.argsort(v[sel])
            ax.plot(v[sel][order], zeta[sel][order], "o-", label=name)
        ax.axhline(0.0, color="k", lw=0.8)
        ax.axhspan(min(float(np.nanmin(zeta)) if np.any(np.isfinite(zeta)) else -0.01, -1e-3) * 1.1, 0.0,
                   color="r", alpha=0.08, label="growing")
        ax.set_xlabel("mean wind speed [m/s]")
        ax.set_ylabel("platform-pitch damping ratio [-]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
    return save_figure(fig, path)
