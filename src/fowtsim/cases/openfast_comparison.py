"""fowtsim against the OpenFAST v5.0 reference runs of the IEA-15 UMaineSemi deck
(docs/validation.md): the fowtsim cases that reproduce OpenFAST's cases A2 (quasi-steady
inflow), A1 (with unsteady airfoil aerodynamics) and A (dynamic inflow, with and without
the unsteady airfoil), and per channel the mean, the standard deviation and the amplitude
at the wave frequency over the last 300 s beside OpenFAST's.

The reference folder holds ``caseX-stats_last300.json`` and ``caseX-key_channels.csv.gz``
per OpenFAST case (``../shared/validation/openfast`` here).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from fowtsim.cases.schema import parse_case
from fowtsim.cases.sweep import SweepCase
from fowtsim.io.errors import InputFileError

# fowtsim case name -> (the OpenFAST case it is compared with, rotor.inflow,
# rotor.unsteady_aero, whether it models that case's rotor: the accuracy target is
# checked on those; dynamic inflow alone shows what the unsteady airfoil adds)
# (examples/validation/<name>.yaml)
OPENFAST_RUNS = {
    "openfast_caseA2_quasi_steady": ("A2", "quasi-steady", "none", True),
    "openfast_caseA1_unsteady_aero": ("A1", "quasi-steady", "hgm", True),
    "openfast_caseA_dynamic_inflow": ("A", "dynamic", "none", False),
    "openfast_caseA_dynamic_inflow_unsteady_aero": ("A", "dynamic", "hgm", True),
}
OPENFAST_CASES = {name: run[0] for name, run in OPENFAST_RUNS.items()}
# fowtsim channel -> OpenFAST channel and its unit's factor to fowtsim's; the thrust:
# AeroDyn's aerodynamic RtFldFxh, and ElastoDyn's shaft RotThrust (weight and inertia too)
CHANNELS = {"PtfmPitch": ("PtfmPitch", 1.0), "RotSpeed": ("RotSpeed", 1.0), "BldPitch1": ("BldPitch1", 1.0),
            "RtFldFxh": ("RtFldFxh", 1e-3), "GenPwr": ("GenPwr", 1.0), "PtfmSurge": ("PtfmSurge", 1.0),
            "RotThrust": ("RotThrust", 1.0), "TwrBsMyt": ("TwrBsMyt", 1.0), "YawBrFxp": ("YawBrFxp", 1.0)}
WAVE_FREQUENCY = 0.1  # Hz
WINDOW = 300.0  # s: the last 300 s of 600


def openfast_cases() -> list[SweepCase]:
    """The deck's own mass and quadratic drag, the curved blade, ROSCO on the hub-height
    wind, dt 0.025 s as OpenFAST; the rotor models of :data:`OPENFAST_RUNS`."""
    base = {"kind": "floating-turbine", "mass": "deck", "duration": "600 s", "dt": "0.025 s",
            "waves": {"kind": "regular", "height": "5 m", "period": "10 s"},
            "wind": {"kind": "steady", "mean": "12 m/s", "shear": 0.0}, "hydro": {"drag": "quadratic"},
            "rotor": {"blade": "curved"}, "control": {"strategy": "rosco", "wind_signal": "hub"},
            "output": {"statistics_after": "300 s"}}
    cases = []
    for name, (_, inflow, unsteady_aero, _) in OPENFAST_RUNS.items():
        rotor = {**base["rotor"], "inflow": inflow}
        if unsteady_aero != "none":
            rotor["unsteady_aero"] = unsteady_aero
        data = {**base, "name": name, "rotor": rotor}
        cases.append(SweepCase(name, {"rotor.inflow": inflow, "rotor.unsteady_aero": unsteady_aero},
                               parse_case(data)))
    return cases


def amplitude(t: np.ndarray, x: np.ndarray, f: float = WAVE_FREQUENCY) -> float:
    """2 |mean((x - mean x) exp(-2 pi i f t))|, the reference's definition."""
    return float(2.0 * abs(np.mean((x - x.mean()) * np.exp(-2j * np.pi * f * t))))


def openfast_figures(ref_dir: Path, case: str) -> dict[str, tuple[float, float, float]]:
    """Mean, std and amplitude at the wave frequency per OpenFAST channel over the last
    300 s: from the time series where the key-channel file has the channel, else (mean
    and std only) from the statistics file."""
    import pandas as pd

    ref_dir = Path(ref_dir)
    series, stats_file = ref_dir / f"case{case}-key_channels.csv.gz", ref_dir / f"case{case}-stats_last300.json"
    for path in (series, stats_file):
        if not path.is_file():
            raise InputFileError(path, f"OpenFAST reference of case {case} not found")
    data = pd.read_csv(series)
    data = data[data["Time[s]"] >= data["Time[s]"].iloc[-1] - WINDOW]
    t = data["Time[s]"].to_numpy()
    out = {}
    for column in data.columns[1:]:
        x = data[column].to_numpy()
        out[column.split("[")[0]] = (float(x.mean()), float(x.std()), amplitude(t, x))
    for name, value in json.loads(stats_file.read_text()).items():
        if isinstance(value, dict) and "std" in value and name not in out:
            out[name] = (value.get("mean", float("nan")), value["std"], float("nan"))
    return out


def compare_run(ds, case_name: str, ref_dir: Path) -> tuple[str, dict[str, tuple[float, ...]]]:
    """(OpenFAST case, {channel: (mean, OpenFAST mean, std, OpenFAST std, amplitude,
    OpenFAST amplitude)}) of one fowtsim run over the last 300 s."""
    of_case = OPENFAST_CASES[case_name]
    reference = openfast_figures(ref_dir, of_case)
    ds = ds.sel(time=slice(float(ds.time[-1]) - WINDOW, None))
    t = ds.time.values
    table = {}
    for ours, (theirs, scale) in CHANNELS.items():
        x = ds[ours].values
        ref_mean, ref_std, ref_amp = (value * scale for value in reference[theirs])
        table[ours] = (float(x.mean()), ref_mean, float(x.std()), ref_std, amplitude(t, x), ref_amp)
    return of_case, table
