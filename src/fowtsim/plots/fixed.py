"""Figures of the bottom-fixed turbine: time series (paper Fig. 10) and the statistics
of several cases, HHwind against RAwind control (Fig. 11)."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import numpy as np

from fowtsim.plots._mpl import channel_panels, finish_series_figure, pyplot, save_figure


def plot_fixed_series(ds, path: str | Path, title: str = "") -> Path:
    plt = pyplot()
    t = ds.time.values
    fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
    ax = axes[0, 0]
    ax.plot(t, ds.Wind1VelX.values, lw=0.6, label="HHwind")
    ax.plot(t, ds.RAwind.values, lw=1.0, label="RAwind")
    if np.isfinite(ds.WindOp.values).any():  # the paper's controller; NaN for the others
        ax.plot(t, ds.WindOp.values, lw=1.0, label="operating point")
    ax.set_ylabel("wind [m/s]")
    ax.legend(fontsize=7)
    channel_panels(axes.flat[1:], ds, ("RotSpeed", "BldPitch1", "GenTq", "GenPwr", "RtFldFxh"))
    finish_series_figure(fig, axes, ds, title)
    return save_figure(fig, path)


def plot_fixed_summary(rows: Mapping[str, list], path: str | Path) -> Path:
    """Mean and standard deviation of rotor speed, pitch, power and thrust against the
    mean wind speed, one line per wind signal (Fig. 11)."""
    plt = pyplot()
    v = np.asarray(rows["mean_wind_speed"], float)
    signals = sorted(set(rows["wind_signal"]))
    panels = [("RotSpeed", "rotor speed [rpm]"), ("BldPitch1", "blade pitch [deg]"),
              ("GenPwr", "generator power [kW]"), ("RtFldFxh", "thrust [kN]")]
    fig, axes = plt.subplots(2, 4, figsize=(15, 6))
    for col, (name, label) in enumerate(panels):
        for sig in signals:
            sel = np.array([s == sig for s in rows["wind_signal"]])
            order = np.argsort(v[sel])
            for row, stat in enumerate(("mean", "std")):
                y = np.asarray(rows[f"{name}_{stat}"], float)[sel][order]
                axes[row, col].plot(v[sel][order], y, "o-", label=sig)
                axes[row, col].set_ylabel(f"{label} {stat}")
        for row in range(2):
            axes[row, col].grid(alpha=0.3)
            axes[row, col].set_xlabel("mean wind speed [m/s]")
    axes[0, 0].legend(fontsize=8)
    fig.tight_layout()
    return save_figure(fig, path)
