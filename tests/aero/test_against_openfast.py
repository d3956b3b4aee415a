"""The rotor's unsteady aerodynamics against OpenFAST v5 on the IEA-15 UMaineSemi deck
(../shared/validation/openfast): case A (dynamic inflow, unsteady airfoil aerodynamics,
the deck as shipped) and case A1 (unsteady airfoil aerodynamics on the quasi-steady
induction), the last 300 s. Kind: cross-code. Issue 12's targets: against case A the
rotor-speed, blade-pitch and aerodynamic-thrust std within 15 %, the platform pitch's mean
and std within 10 %."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
OPENFAST = ROOT.parent / "shared" / "validation" / "openfast"

pytestmark = pytest.mark.skipif(not OPENFAST.is_dir(), reason="the shared OpenFAST reference runs are not here")


def _last_300s(name: str):
    import fowtsim

    ds = fowtsim.simulate(ROOT / "examples" / "validation" / f"{name}.yaml").dataset
    return ds.sel(time=slice(300.0, None))


def _stats(case: str) -> dict:
    return json.loads((OPENFAST / f"case{case}-stats_last300.json").read_text())


def test_dynamic_inflow_and_unsteady_airfoil_against_case_a():
    ds = _last_300s("openfast_caseA_dynamic_inflow_unsteady_aero")
    stats = _stats("A")
    for ours, scale, rel in (("RotSpeed", 1.0, 0.15), ("BldPitch1", 1.0, 0.15), ("RtFldFxh", 1e-3, 0.15),
                             ("PtfmPitch", 1.0, 0.10)):
        assert float(ds[ours].std()) == pytest.approx(stats[ours]["std"] * scale, rel=rel), ours
    assert float(ds.PtfmPitch.mean()) == pytest.approx(stats["PtfmPitch"]["mean"], rel=0.10)


def test_unsteady_airfoil_against_case_a1():
    """Quasi-steady induction: the unsteady airfoil brings fowtsim as close to case A1 as
    the quasi-steady rotor is to case A2 (5 %), though A1 also has the tower's influence."""
    ds = _last_300s("openfast_caseA1_unsteady_aero")
    stats = _stats("A1")
    for ours, scale in (("RotSpeed", 1.0), ("BldPitch1", 1.0), ("RtFldFxh", 1e-3), ("PtfmPitch", 1.0)):
        assert float(ds[ours].std()) == pytest.approx(stats[ours]["std"] * scale, rel=0.05), ours
