"""matplotlib on the Agg backend, and atomic saving of figures."""

from __future__ import annotations

from pathlib import Path

from fowtsim.io.tables import atomic_path


def pyplot():
    """``matplotlib.pyplot`` on the non-interactive Agg backend (imported on first use)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig, path: str | Path, dpi: int = 120) -> Path:
    """Save ``fig`` as PNG atomically (an interrupted save keeps the earlier file) and close it."""
    with atomic_path(path) as tmp:
        fig.savefig(tmp, dpi=dpi, format="png")
    pyplot().close(fig)
    return Path(path)


def channel_panels(axes, ds, names) -> None:
    """Each named channel of ``ds`` against time on its own axis, labelled with its units."""
    t = ds.time.values
    for ax, name in zip(axes, names):
        ax.plot(t, ds[name].values, lw=0.8)
        ax.set_ylabel(f"{name} [{ds[name].attrs.get('units', '')}]")


def finish_series_figure(fig, axes, ds, title: str) -> None:
    """Grid, time labels on the bottom row, and the run's strategy and wind signal in the title."""
    for ax in axes.flat:
        ax.grid(alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("time [s]")
    fig.suptitle(f"{title} ({ds.attrs.get('strategy', '')}, {ds.attrs.get('wind_signal', '')} signal)")
    fig.tight_layout()
