"""docs/case-reference.md is generated from the schema and must be current. Kind: regression."""

from __future__ import annotations

from pathlib import Path

from fowtsim.cases.reference import case_reference


def test_case_reference_is_current():
    doc = Path(__file__).parents[2] / "docs" / "case-reference.md"
    assert doc.read_text().strip() == case_reference().strip(), (
        "regenerate with: python -m fowtsim.cases.reference > docs/case-reference.md")
    for key in ("waves.hs", "hydro.drag", "mooring.model", "wind.mean", "control.strategy", "class"):
        assert key in doc.read_text()
