"""Damage-equivalent loads against wind speed, one line per strategy (``fowtsim loads``)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fowtsim.plots._mpl import pyplot, save_figure

MAIN_CHANNELS = ("TwrBsMyt", "TwrBsMxt", "YawBrMyp", "RotThrust")


def plot_del_against_wind(runs: dict[str, list], channels: list[str], path: str | Path) -> Path:
    """One panel per main load channel present (tower-base fore-aft and side-side
    moments, yaw-bearing moment, shaft thrust): the DEL of each run against its mean wind
    speed, a line per strategy."""
    plt = pyplot()
    shown = [c for c in MAIN_CHANNELS if c in channels] or list(channels)[:4]
    fig, axes = plt.subplots(1, max(len(shown), 1), figsize=(4.2 * max(len(shown), 1), 3.6), squeeze=False)
    strategies = sorted(set(runs.get("strategy", [])))
    wind = np.asarray(runs.get("mean_wind_speed", []), float)
    for ax, name in zip(axes[0], shown):
        dels = np.asarray(runs.get(f"{name}_del", [np.nan] * wind.size), float)
        for s in strategies:
            pick = np.array([x == s for x in runs["strategy"]]) & np.isfinite(wind)
            order = np.argsort(wind[pick])
            ax.plot(wind[pick][order], dels[pick][order], "o-", label=s or "?")
        ax.set_xlabel("mean wind speed [m/s]")
        ax.set_ylabel(f"{name} DEL (1 Hz)")
        ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=8)
    fig.tight_layout()
    return save_figure(fig, path)
