"""Wind figures: hub-height and rotor-averaged series (paper Fig. 10a), spectra against
the Kaimal target, coherence against the IEC target."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fowtsim.plots._mpl import pyplot, save_figure


def plot_wind_series(t: np.ndarray, hh: np.ndarray, ra: np.ndarray, path: str | Path, title: str = "") -> Path:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(10, 3.6))
    ax.plot(t, hh, lw=0.7, label=f"HHwind (std {hh.std():.2f} m/s)")
    ax.plot(t, ra, lw=1.0, label=f"RAwind (std {ra.std():.2f} m/s)")
    ax.set_xlabel("time [s]")
    ax.set_ylabel("wind speed [m/s]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    ax.set_title(title, fontsize=9)
    fig.tight_layout()
    return save_figure(fig, path)


def plot_spectra(curves: list[tuple[str, np.ndarray, np.ndarray, np.ndarray]], path: str | Path) -> Path:
    """``curves``: (label, f, estimated PSD, target PSD) per component."""
    plt = pyplot()
    fig, axes = plt.subplots(1, len(curves), figsize=(4.2 * len(curves), 3.6), squeeze=False)
    for ax, (label, f, s, target) in zip(axes[0], curves):
        keep = f > 0
        ax.loglog(f[keep], s[keep], lw=0.8, label="generated (Welch)")
        ax.loglog(f[keep], target[keep], "k--", lw=1.0, label="Kaimal target")
        ax.set_xlabel("frequency [Hz]")
        ax.set_ylabel(f"S_{label} [m^2/s]")
        ax.grid(alpha=0.3, which="both")
        ax.legend(fontsize=8)
    fig.tight_layout()
    return save_figure(fig, path)


def plot_coherence(curves: list[tuple[str, np.ndarray, np.ndarray, np.ndarray]], path: str | Path) -> Path:
    """``curves``: (label, f, estimated coherence, IEC target) per separation."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.5, 4))
    for label, f, coh, target in curves:
        line, = ax.plot(f, coh, lw=0.8, label=f"{label} generated")
        ax.plot(f, target, "--", color=line.get_color(), lw=1.2, label=f"{label} IEC")
    ax.set_xlim(0, 0.3)
    ax.set_ylim(0, 1.05)
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("coherence of u [-]")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    return save_figure(fig, path)
