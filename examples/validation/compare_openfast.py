"""fowtsim against the OpenFAST v5.0 reference runs of the IEA-15 UMaineSemi deck
(docs/validation.md): runs the case files of this folder and prints, per case and
channel, the mean, the standard deviation and the amplitude at the wave frequency
(0.1 Hz) over the last 300 s beside OpenFAST's, and the differences.

    python examples/validation/compare_openfast.py [REFERENCE_DIR]

REFERENCE_DIR holds caseX-stats_last300.json and caseX-key_channels.csv.gz (default:
../shared/validation/openfast next to the repository). Prints a JSON line last with the
relative differences of the standard deviations.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path

import numpy as np
import pandas as pd

import fowtsim

HERE = Path(__file__).resolve().parent
# fowtsim case file -> the OpenFAST case it reproduces
CASES = {"openfast_caseA2_quasi_steady.yaml": "A2", "openfast_caseA_dynamic_inflow.yaml": "A"}
# fowtsim channel -> OpenFAST channel (and its unit's factor to fowtsim's); the thrust:
# AeroDyn's aerodynamic RtFldFxh, and ElastoDyn's shaft RotThrust (weight and inertia too)
CHANNELS = {"PtfmPitch": ("PtfmPitch", 1.0), "RotSpeed": ("RotSpeed", 1.0), "BldPitch1": ("BldPitch1", 1.0),
            "RtFldFxh": ("RtFldFxh", 1e-3), "GenPwr": ("GenPwr", 1.0), "PtfmSurge": ("PtfmSurge", 1.0),
            "RotThrust": ("RotThrust", 1.0), "TwrBsMyt": ("TwrBsMyt", 1.0), "YawBrFxp": ("YawBrFxp", 1.0)}
WAVE_FREQUENCY = 0.1  # Hz
WINDOW = 300.0        # s: the last 300 s of 600


def amplitude(t: np.ndarray, x: np.ndarray, f: float = WAVE_FREQUENCY) -> float:
    """2 |mean((x - mean x) exp(-2 pi i f t))|, the reference's definition."""
    return float(2.0 * abs(np.mean((x - x.mean()) * np.exp(-2j * np.pi * f * t))))


def openfast_figures(ref_dir: Path, case: str) -> dict:
    """Mean, std and amplitude at the wave frequency per OpenFAST channel over the last
    300 s: from the time series where the key-channel file has the channel, else (mean
    and std only) from the statistics file."""
    data = pd.read_csv(ref_dir / f"case{case}-key_channels.csv.gz")
    data = data[data["Time[s]"] >= data["Time[s]"].iloc[-1] - WINDOW]
    t = data["Time[s]"].to_numpy()
    out = {}
    for column in data.columns[1:]:
        x = data[column].to_numpy()
        out[column.split("[")[0]] = (float(x.mean()), float(x.std()), amplitude(t, x))
    stats = json.loads((ref_dir / f"case{case}-stats_last300.json").read_text())
    for name, value in stats.items():
        if isinstance(value, dict) and "std" in value and name not in out:
            out[name] = (value.get("mean", float("nan")), value["std"], float("nan"))
    return out


def main(ref_dir: Path) -> dict:
    summary = {}
    for case_file, of_case in CASES.items():
        reference = openfast_figures(ref_dir, of_case)
        run = fowtsim.simulate(HERE / case_file)
        ds = run.dataset
        ds = ds.sel(time=slice(float(ds.time[-1]) - WINDOW, None))
        t = ds.time.values
        print(f"\n{case_file} against OpenFAST case {of_case}")
        print(f"{'channel':10s} {'mean':>10s} {'OpenFAST':>10s} {'std':>9s} {'OpenFAST':>9s} {'diff':>7s} "
              f"{'amp 0.1Hz':>9s} {'OpenFAST':>9s}")
        for ours, (theirs, scale) in CHANNELS.items():
            x = ds[ours].values
            ref_mean, ref_std, ref_amp = (value * scale for value in reference[theirs])
            mean, std = float(x.mean()), float(x.std())
            amp = amplitude(t, x)
            diff = std / ref_std - 1.0
            summary[f"{of_case}_{ours}_std"] = round(diff, 4)
            summary[f"{of_case}_{ours}_mean"] = round(mean / ref_mean - 1.0, 4)
            print(f"{ours:10s} {mean:10.3f} {ref_mean:10.3f} {std:9.4f} {ref_std:9.4f} {100 * diff:+6.1f}% "
                  f"{amp:9.4f} {ref_amp:9.4f}")
    print(json.dumps(summary))
    return summary


if __name__ == "__main__":
    default = HERE.parents[2] / "shared" / "validation" / "openfast"
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else default)
