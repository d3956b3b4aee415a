"""Every error path gives one clear line naming what is wrong. Kind: bad input."""

from __future__ import annotations

from pathlib import Path

import pytest
from click.testing import CliRunner

from fowtsim.cli import main
from fowtsim.io.errors import InputFileError
from fowtsim.io.openfast import read_airfoil_polar
from fowtsim.io.turbines import load_turbine
from fowtsim.model.rotor import Airfoil, ModelError


def test_unknown_turbine_name():
    with pytest.raises(InputFileError, match="unknown turbine 'NREL-6MW'.*IEA-15-240-RWT"):
        load_turbine("NREL-6MW")


def test_missing_file(tmp_path):
    with pytest.raises(InputFileError, match="windIO turbine file not found"):
        load_turbine(tmp_path / "nowhere.yaml")
    with pytest.raises(InputFileError, match="OpenFAST input file not found"):
        load_turbine(tmp_path / "nowhere.fst")


def _polar_file(tmp_path: Path, rows: list[str]) -> Path:
    text = "\n".join(["! polar", "1  NumTabs  ! tables", "3.0  Re  ! Re", f"{len(rows)}  NumAlf  ! n",
                      "!  Alpha Cl Cd Cm", "!  (deg) (-) (-) (-)", *rows, ""])
    p = tmp_path / "polar.dat"
    p.write_text(text)
    return p


def test_polar_with_too_few_points(tmp_path):
    p = _polar_file(tmp_path, ["0.0  0.5  0.01  0.0"])
    with pytest.raises(InputFileError, match="polar.dat: NumAlf: a polar needs at least 2 points"):
        read_airfoil_polar(p)
    with pytest.raises(ModelError, match="at least 2 angle-of-attack points"):
        Airfoil("x", [0.0], [0.5], [0.01])


def test_polar_not_covering_full_circle(tmp_path):
    p = _polar_file(tmp_path, ["-20 -1.0 0.05 0", "0 0.3 0.01 0", "20 1.2 0.1 0"])
    with pytest.raises(InputFileError, match="covers -20..20 deg"):
        read_airfoil_polar(p)


def test_truncated_polar_table(tmp_path):
    p = _polar_file(tmp_path, ["-180 0 0.02 0", "0 0.3 0.01 0"])
    p.write_text(p.read_text().replace("2  NumAlf", "5  NumAlf"))
    with pytest.raises(InputFileError, match="table expected 5 rows"):
        read_airfoil_polar(p)


@pytest.mark.parametrize("turbine", ["NREL-6MW", "/no/such/turbine.yaml", "/no/such/deck.fst"])
def test_cli_prints_one_error_line(turbine):
    result = CliRunner().invoke(main, ["steady", "--turbine", turbine, "--info"])
    assert result.exit_code == 2
    lines = [ln for ln in result.output.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith("fowtsim: error:") and turbine in lines[0]
