"""Figures of the paper's studies that compare runs on the same axes (``fowtsim
reproduce``): time series of several runs overlaid (Figs. 10, 13, 15, 16), quantities
against the mean wind speed with a band over seeds (Figs. 25, 28)."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from fowtsim.plots._mpl import pyplot, save_figure

LABELS = {"PtfmPitch": "platform pitch [deg]", "RelWindX": "relative wind at the hub [m/s]",
          "BldPitch1": "blade pitch [deg]", "RtFldFxh": "thrust [kN]", "RotSpeed": "rotor speed [rpm]",
          "GenPwr": "generator power [kW]", "Wind1VelX": "hub-height wind [m/s]", "RAwind": "rotor-average wind [m/s]",
          "PtfmSurge": "platform surge [m]", "GenTq": "generator torque [kN m]"}


def plot_overlaid_series(datasets: Sequence, labels: Sequence[str], channels: Sequence[str], path: str | Path,
                         title: str = "", start: float | None = None, end: float | None = None,
                         wind_channels: Sequence[str] | None = None) -> Path:
    """One panel per channel, one line per run (the paper's time-series figures).
    ``wind_channels`` (one per run) puts each run's own wind signal in the first panel."""
    plt = pyplot()
    panels = list(channels) if wind_channels is None else ["wind", *channels]
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 1.9 * len(panels) + 0.6), sharex=True, squeeze=False)
    axes = axes[:, 0]
    for k, (ds, label) in enumerate(zip(datasets, labels)):
        w = ds.sel(time=slice(start, end))
        t = w.time.values
        for ax, name in zip(axes, panels):
            if name == "wind":
                ch = wind_channels[k]
                ax.plot(t, w[ch].values, lw=0.7, label=f"{label}: {ch}")
                ax.set_ylabel("wind [m/s]")
            elif name in w:
                ax.plot(t, w[name].values, lw=0.8, label=label)
                ax.set_ylabel(LABELS.get(name, f"{name} [{w[name].attrs.get('units', '')}]"), fontsize=8)
    for ax in axes:
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7, ncol=min(len(labels), 4))
    axes[-1].set_xlabel("time [s]")
    fig.suptitle(title, fontsize=10)
    fig.tight_layout()
    return save_figure(fig, path)


def plot_against_wind(wind_speeds: Sequence[float], curves: Mapping[str, tuple[Sequence, Sequence, Sequence]],
                      ylabel: str, path: str | Path, title: str = "", threshold: float | None = None,
                      paper: Mapping[str, tuple[Sequence, Sequence]] | None = None) -> Path:
    """Lines against the mean wind speed: ``curves[label] = (mean, low, high)`` (the band
    is the spread over seeds; low = high = mean for one seed); a dashed ``threshold``;
    ``paper[label] = (wind speeds, values)`` the paper's printed values as crosses."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 4.2))
    v = np.asarray(wind_speeds, float)
    for label, (mean, low, high) in curves.items():
        line, = ax.plot(v, mean, "o-", label=label)
        low, high = np.asarray(low, float), np.asarray(high, float)
        if np.any(high > low):
            ax.fill_between(v, low, high, color=line.get_color(), alpha=0.2, lw=0)
    for label, (x, y) in (paper or {}).items():
        ax.plot(x, y, "kx", ms=7, label=f"paper: {label}")
    if threshold is not None:
        ax.axhline(threshold, color="k", ls="--", lw=0.8)
    ax.set_xlabel("mean wind speed [m/s]")
    ax.set_ylabel(ylabel)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title, fontsize=10)
    fig.tight_layout()
    return save_figure(fig, path)
