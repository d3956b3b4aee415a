"""Figures of the floating turbine: time series (paper Figs. 13, 15, 16), thrust against
hub velocity under imposed motion (Figs. 14, 18), and statistics of several cases
against the mean wind speed, one line per control strategy (Figs. 19-22, 24, 25)."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from fowtsim.plots._mpl import channel_panels, finish_series_figure, pyplot, save_figure

SERIES = ("PtfmPitch", "RelWindX", "BldPitch1", "RtFldFxh", "RotSpeed", "PtfmSurge")


def plot_floating_series(ds, path: str | Path, title: str = "") -> Path:
    fig, axes = pyplot().subplots(3, 2, figsize=(11, 8), sharex=True)
    channel_panels(axes.flat, ds, SERIES)
    finish_series_figure(fig, axes, ds, title)
    return save_figure(fig, path)


def plot_thrust_loops(datasets: Sequence, labels: Sequence[str], path: str | Path, start: float = 0.0,
                      title: str = "") -> Path:
    """Thrust against hub fore-aft velocity, one loop per run (Figs. 14, 18)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6, 5))
    for ds, label in zip(datasets, labels):
        w = ds.sel(time=slice(start, None))
        ax.plot(w.HubTVxi.values, w.RtFldFxh.values, lw=1.0, label=label)
    ax.set_xlabel("hub fore-aft velocity [m/s]")
    ax.set_ylabel("thrust [kN]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title)
    fig.tight_layout()
    return save_figure(fig, path)


def plot_floating_summary(rows: Mapping[str, list], path: str | Path) -> Path:
    """Platform pitch, rotor speed, power and thrust statistics against the mean wind
    speed, one line per strategy, and the overspeed ratio with the 20 % threshold."""
    plt = pyplot()
    v = np.asarray(rows["mean_wind_speed"], float)
    strategies = list(dict.fromkeys(rows["strategy"]))
    panels = [("PtfmPitch_mean", "pitch mean [deg]"), ("PtfmPitch_std", "pitch std [deg]"),
              ("PtfmPitch_max", "pitch max [deg]"), ("RtFldFxh_max", "thrust max [kN]"),
              ("RotSpeed_mean", "rotor speed mean [rpm]"), ("RotSpeed_std", "rotor speed std [rpm]"),
              ("GenPwr_mean", "power mean [kW]"), ("overspeed_ratio", "overspeed ratio [-]")]
    fig, axes = plt.subplots(2, 4, figsize=(15, 7))
    for ax, (key, label) in zip(axes.flat, panels):
        for name in strategies:
            sel = np.array([s == name for s in rows["strategy"]])
            order = np.argsort(v[sel])
            ax.plot(v[sel][order], np.asarray(rows[key], float)[sel][order], "o-", label=name)
        if key == "overspeed_ratio":
            ax.axhline(0.2, color="k", ls="--", lw=0.8)
        ax.set_ylabel(label)
        ax.set_xlabel("mean wind speed [m/s]")
        ax.grid(alpha=0.3)
    axes[0, 0].legend(fontsize=8)
    fig.tight_layout()
    return save_figure(fig, path)


def plot_pitch_spectra(curves: Sequence[tuple[str, np.ndarray, np.ndarray]], path: str | Path,
                       f_max: float = 0.25) -> Path:
    """Platform-pitch PSDs of several runs, mean removed (Figs. 17, 23, 26); ``curves`` =
    (label, f [Hz], S [deg^2/Hz])."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for label, f, psd in curves:
        keep = (f > 0) & (f <= f_max)
        ax.semilogy(f[keep], psd[keep], lw=1.0, label=label)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("platform pitch PSD [deg$^2$/Hz]")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=7)
    fig.tight_layout()
    return save_figure(fig, path)
