"""Plots of platform time series and free decays (matplotlib, imported lazily)."""

from __future__ import annotations

from pathlib import Path


from fowtsim.plots._mpl import pyplot, save_figure


def plot_platform_series(ds, path: str | Path, title: str = "") -> Path:
    """Six platform DOFs, the wave elevation and the fairlead tensions against time."""
    plt = pyplot()
    names = ["PtfmSurge", "PtfmSway", "PtfmHeave", "PtfmRoll", "PtfmPitch", "PtfmYaw", "Wave1Elev"]
    tens = [k for k in ds.data_vars if k.startswith("FairTen")]
    fig, axes = plt.subplots(4, 2, figsize=(11, 9), sharex=True)
    t = ds.time.values
    for ax, name in zip(axes.flat, names):
        ax.plot(t, ds[name].values, lw=0.8)
        ax.set_ylabel(f"{name} [{ds[name].attrs.get('units', '')}]")
        ax.grid(alpha=0.3)
    ax = axes.flat[-1]
    for k in tens:
        ax.plot(t, ds[k].values, lw=0.8, label=k)
    if tens:
        ax.legend(fontsize=7)
        ax.set_ylabel("fairlead tension [kN]")
    ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(title)
    fig.tight_layout()
    return save_figure(fig, path)


def plot_decays(records: list[tuple[str, object, dict]], path: str | Path) -> Path:
    """One panel per free-decay test: the DOF against time, period and damping in the title."""
    plt = pyplot()
    n = len(records)
    fig, axes = plt.subplots(n, 1, figsize=(9, 2.3 * n), squeeze=False)
    for ax, (channel, ds, r) in zip(axes[:, 0], records):
        ax.plot(ds.time.values, ds[channel].values, lw=0.9)
        ax.axhline(r["equilibrium"], color="k", lw=0.5, ls="--")
        ax.set_ylabel(f"{channel} [{ds[channel].attrs.get('units', '')}]")
        ax.set_title(f"{r['dof']}: T = {r['period_s']:.2f} s, f = {r['frequency_hz']:.4f} Hz, "
                     f"zeta = {r['damping_ratio']:.3f}", fontsize=9)
        ax.grid(alpha=0.3)
    axes[-1, 0].set_xlabel("time [s]")
    fig.tight_layout()
    return save_figure(fig, path)



