"""Controller figures: the platform-feedback gains against wind speed (paper Fig. 12)."""

from __future__ import annotations

from pathlib import Path
from typing import Mapping

import numpy as np

from fowtsim.plots._mpl import pyplot, save_figure


def plot_gains(columns: Mapping[str, np.ndarray], rated_wind_speed: float, constant_k_beta_deg: float,
               path: str | Path) -> Path:
    """Fig. 12: k_beta of Eq. (29), its polynomial transition and the constant k_beta;
    with k_tau of Eq. (31) and the PI gains in further panels."""
    plt = pyplot()
    v = np.asarray(columns["wind_speed"])
    fig, axes = plt.subplots(1, 3, figsize=(14, 4))
    ax = axes[0]
    ax.plot(v, columns["k_beta_eq29_deg_s_per_m"], "b-", label="Eq. (29)")
    ax.plot(v, columns["k_beta_deg_s_per_m"], "g-.", lw=2, label="with polynomial transition")
    above = v >= rated_wind_speed
    ax.plot(v[above], np.full(above.sum(), constant_k_beta_deg), "r--", label="constant k_beta")
    ax.set_ylabel("k_beta [deg/(m/s)]")
    ax2 = axes[1]
    ax2.plot(v, np.asarray(columns["k_tau_nm_s_per_m"]) / 1e3, "k-")
    ax2.set_ylabel("k_tau, Eq. (31) [kN m/(m/s)]")
    ax3 = axes[2]
    ax3.plot(v, columns["pitch_kp_s"], label="pitch k_p [s]")
    ax3.plot(v, columns["pitch_ki"], label="pitch k_i [-]")
    ax3.set_ylabel("pitch PI gains")
    for a in axes:
        a.axvline(rated_wind_speed, color="0.6", lw=0.8, ls=":")
        a.set_xlabel("wind speed [m/s]")
        a.grid(alpha=0.3)
    axes[0].legend(fontsize=8)
    ax3.legend(fontsize=8)
    fig.tight_layout()
    return save_figure(fig, path)
