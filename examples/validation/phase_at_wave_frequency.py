"""Amplitude and phase at the wave frequency (0.1 Hz) of the rotor's answer, fowtsim against
the three OpenFAST reference runs (docs/validation.md, "The phase at the wave frequency"):
the complex amplitude 2 mean((x - mean x) exp(-2 pi i f t)) over the last 300 s, its phase
relative to the platform pitch. The phase tells a lagging model (unsteady airfoil
aerodynamics) from a weaker one, which a standard deviation cannot.

    python examples/validation/phase_at_wave_frequency.py [REFERENCE_DIR] [RUN.nc ...]

REFERENCE_DIR (default ../shared/validation/openfast next to the repository) holds the
caseX-key_channels.csv.gz files; RUN.nc are fowtsim results of this folder's case files
(default: the four cases are run first, about a minute).
"""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pandas as pd
import xarray as xr

HERE = Path(__file__).resolve().parent
CHANNELS = ("PtfmPitch", "PtfmSurge", "RotSpeed", "BldPitch1", "RotThrust")
WAVE_FREQUENCY = 0.1  # Hz
START = 300.0  # s


def complex_amplitude(t: np.ndarray, x: np.ndarray, f: float = WAVE_FREQUENCY) -> complex:
    keep = t >= START
    t, x = t[keep], x[keep] - x[keep].mean()
    return complex(2.0 * np.mean(x * np.exp(-2j * np.pi * f * t)))


def openfast_run(path: Path) -> dict[str, complex]:
    data = pd.read_csv(path)
    data.columns = [c.split("[")[0] for c in data.columns]
    return {c: complex_amplitude(data["Time"].to_numpy(), data[c].to_numpy()) for c in CHANNELS}


def fowtsim_run(path: Path) -> dict[str, complex]:
    with xr.open_dataset(path) as ds:
        t = ds["time"].to_numpy()
        return {c: complex_amplitude(t, ds[c].to_numpy()) for c in CHANNELS if c in ds}


def main(ref_dir: Path, runs: list[Path]) -> dict[str, dict[str, complex]]:
    rows = {f"OpenFAST {case}": openfast_run(ref_dir / f"case{case}-key_channels.csv.gz") for case in ("A2", "A1", "A")}
    if not runs:
        import tempfile

        import fowtsim
        from fowtsim.cases.openfast_comparison import OPENFAST_CASES

        out = Path(tempfile.mkdtemp(prefix="phase_"))
        for name in OPENFAST_CASES:
            fowtsim.simulate(HERE / f"{name}.yaml", out)
        runs = sorted(out.glob("*.nc"))
    for path in runs:
        rows[f"fowtsim {path.stem}"] = fowtsim_run(path)
    print(f"amplitude / phase against PtfmPitch [deg] at {WAVE_FREQUENCY} Hz, t >= {START:g} s")
    for name, row in rows.items():
        pitch = row["PtfmPitch"]
        cells = "  ".join(f"{c} {abs(v):.4g} / {np.degrees(np.angle(v / pitch)):+.0f}" for c, v in row.items())
        print(f"{name:45s} {cells}")
    return rows


if __name__ == "__main__":
    default = HERE.parents[2] / "shared" / "validation" / "openfast"
    args = sys.argv[1:]
    ref = Path(args.pop(0)) if args and not args[0].endswith(".nc") else default
    main(ref, [Path(a) for a in args])
