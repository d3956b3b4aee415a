"""Figures of the steady-state study: operating points (paper Fig. 7), Cp/Ct surfaces
(Fig. 8) and Cp/Ct against wind speed with a reference (Fig. 9)."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from fowtsim.plots._mpl import pyplot, save_figure


def _region_spans(ax, wind: np.ndarray, region: Sequence[str]) -> None:
    colours = {"1.5": "#f2f2f2", "2": "#e3f0fb", "2.5": "#fdf3d9", "3": "#fbe4e4"}
    start = 0
    for k in range(1, len(region) + 1):
        if k == len(region) or region[k] != region[start]:
            ax.axvspan(wind[start], wind[min(k, len(region) - 1)],
                       color=colours.get(region[start], "white"), lw=0, zorder=0)
            start = k


def plot_operating_points(columns: Mapping[str, Sequence], path: str | Path, title: str = "") -> Path:
    """Fig. 7: rotor speed, pitch, TSR, torque, power and thrust against wind speed."""
    plt = pyplot()
    v = np.asarray(columns["wind_speed"], float)
    region = list(columns["region"])
    panels = [
        ("rotor_speed_rpm", "rotor speed [rpm]", 1.0),
        ("pitch_deg", "blade pitch [deg]", 1.0),
        ("tsr", "tip-speed ratio [-]", 1.0),
        ("generator_torque_knm", "generator torque [MN m]", 1e-3),
        ("aero_power_kw", "power [MW]", 1e-3),
        ("thrust_kn", "thrust [MN]", 1e-3),
    ]
    fig, axes = plt.subplots(2, 3, figsize=(12, 6.5), sharex=True)
    for ax, (key, label, factor) in zip(axes.flat, panels):
        _region_spans(ax, v, region)
        ax.plot(v, np.asarray(columns[key], float) * factor, "o-", ms=3, label="aerodynamic"
                if key == "aero_power_kw" else None)
        if key == "aero_power_kw":
            ax.plot(v, np.asarray(columns["electrical_power_kw"], float) * factor, "s--", ms=3,
                    label="electrical")
            ax.legend(fontsize=8)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("wind speed [m/s]")
    fig.suptitle(title or "Steady-state operating points (regions 1.5 / 2 / 3 shaded)")
    fig.tight_layout()
    save_figure(fig, path)
    return Path(path)


def plot_performance_surfaces(tsr: np.ndarray, pitch_deg: np.ndarray, cp: np.ndarray,
                              ct: np.ndarray, columns: Mapping[str, Sequence],
                              path: str | Path) -> Path:
    """Fig. 8: Cp and Ct contours over pitch x TSR with the operating points on top."""
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(12, 5))
    region = np.asarray(columns["region"])
    op_tsr = np.asarray(columns["tsr"], float)
    op_pitch = np.asarray(columns["pitch_deg"], float)
    styles = {"1.5": ("k-.", "region 1.5"), "2": ("bo", "region 2"), "3": ("r--", "region 3")}
    for ax, data, name, levels in ((axes[0], cp, "C_P", np.linspace(0.0, 0.5, 21)),
                                   (axes[1], ct, "C_T", np.linspace(0.0, 1.2, 25))):
        cs = ax.contourf(pitch_deg, tsr, data, levels=levels, extend="both", cmap="viridis")
        fig.colorbar(cs, ax=ax, label=f"${name}$")
        for key, (style, label) in styles.items():
            sel = region == key
            if np.any(sel):
                ax.plot(op_pitch[sel], op_tsr[sel], style, lw=2, ms=5, label=label)
        ax.set_xlabel("blade pitch [deg]")
        ax.set_ylabel("tip-speed ratio [-]")
        ax.legend(fontsize=8, loc="upper right")
    fig.tight_layout()
    save_figure(fig, path)
    return Path(path)


def plot_coefficients(columns: Mapping[str, Sequence], path: str | Path,
                      reference: Mapping[str, Sequence] | None = None,
                      reference_label: str = "reference") -> Path:
    """Fig. 9: Cp and Ct against wind speed, with an optional reference on the same schedule."""
    plt = pyplot()
    v = np.asarray(columns["wind_speed"], float)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2))
    for ax, key in zip(axes, ("cp", "ct")):
        ax.plot(v, np.asarray(columns[key], float), "o-", ms=4, label="fowtsim BEMT")
        if reference is not None:
            ax.plot(reference["wind_speed"], reference[key], "x", ms=7, label=reference_label)
        ax.set_xlabel("wind speed [m/s]")
        ax.set_ylabel(f"$C_{key[1].upper()}$ [-]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    save_figure(fig, path)
    return Path(path)
