"""Refactor guard: a few example cases, cut to 150 s, give the channels recorded before the
coupling core was restructured (issue 11), to 1e-9 of each channel's range. Kind:
regression (a physics change that moves these must regenerate the file on purpose:
``python tests/sim/test_reference_runs.py`` writes it, and the commit says why)."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
DATA = ROOT / "tests" / "data" / "reference_runs.npz"
CASES = ("examples/fixed_table2/fixed_12mps_RA.yaml", "examples/floating/table5_regular_12mps_modified.yaml",
         "examples/floating/fig13_still_12mps_baseline.yaml", "examples/platform_regular_waves.yaml")
EVERY = 20  # keep every 20th sample


def _run(case_file: str):
    from fowtsim.cases.runner import simulate
    from fowtsim.cases.schema import parse_case

    path = ROOT / case_file
    data = yaml.safe_load(path.read_text())
    data["duration"] = "150 s"
    data.setdefault("output", {})["plots"] = False
    return simulate(parse_case(data, path), None, path).dataset


def _key(case_file: str, channel: str) -> str:
    return f"{Path(case_file).stem}/{channel}"


@pytest.mark.parametrize("case_file", CASES)
def test_channels_match_the_recorded_reference(case_file):
    ref = np.load(DATA)
    ds = _run(case_file)
    names = [k.split("/", 1)[1] for k in ref.files if k.startswith(Path(case_file).stem + "/")]
    assert names and set(names) == set(ds.data_vars), set(names) ^ set(ds.data_vars)
    for name in names:
        want = ref[_key(case_file, name)]
        got = ds[name].values[::EVERY]
        scale = max(float(np.nanmax(np.abs(want))), 1e-30)
        assert np.array_equal(np.isnan(got), np.isnan(want)), name
        assert np.nanmax(np.abs(got - want)) <= 1e-9 * scale, name


if __name__ == "__main__" and "--write" in sys.argv:
    arrays = {}
    for case_file in CASES:
        ds = _run(case_file)
        arrays.update({_key(case_file, k): ds[k].values[::EVERY] for k in ds.data_vars})
    DATA.parent.mkdir(exist_ok=True)
    np.savez_compressed(DATA, **arrays)
    print("wrote", DATA)
