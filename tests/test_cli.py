"""The command line and the public API: `fowtsim steady` writes the files the issue names;
`import fowtsim` is lazy and `fowtsim.simulate` runs a case file. Kind: regression."""

from __future__ import annotations

import csv

import pytest
import xarray as xr
from click.testing import CliRunner

from fowtsim.cli import main

REQUIRED = ["wind_speed", "rotor_speed_rpm", "pitch_deg", "tsr", "aero_power_kw",
            "aero_torque_knm", "thrust_kn", "cp", "ct", "dtau_domega_knm_s_per_rad",
            "dtau_dbeta_knm_per_rad", "dtau_dv_knm_s_per_m", "dthrust_domega_kn_s_per_rad",
            "dthrust_dbeta_kn_per_rad", "dthrust_dv_kn_s_per_m",
            "dthrust_dv_closed_loop_kn_s_per_m", "dtau_dv_closed_loop_knm_s_per_m"]


def test_help_lists_subcommands():
    result = CliRunner().invoke(main, ["--help"])
    assert result.exit_code == 0 and "steady" in result.output


def test_steady_writes_outputs(tmp_path):
    out = tmp_path / "steady"
    result = CliRunner().invoke(main, ["steady", "--out", str(out), "--n-radial", "20",
                                       "--n-azimuth", "4"])
    assert result.exit_code == 0, result.output
    assert "rated wind speed" in result.output
    with open(out / "operating_points.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert set(REQUIRED) <= set(rows[0])
    assert float(rows[0]["wind_speed"]) == 3.0 and float(rows[-1]["wind_speed"]) == 25.0
    ds = xr.open_dataset(out / "performance_surfaces.nc")
    assert set(ds.data_vars) == {"cp", "ct", "cq"} and ds.cp.dims == ("tsr", "pitch")
    for name in ("fig7_operating_points.png", "fig8_performance_surfaces.png", "fig9_cp_ct.png"):
        assert (out / name).stat().st_size > 10_000


def test_info_prints_rotor_inertia():
    result = CliRunner().invoke(main, ["steady", "--info"])
    assert result.exit_code == 0 and "rotor inertia I_r" in result.output


def test_the_public_api_is_lazy_and_runs_a_case_file(tmp_path):
    import subprocess
    import sys

    code = "import sys, fowtsim; print('numba' in sys.modules, 'xarray' in sys.modules, sorted(fowtsim.__all__))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.startswith("False False")  # import fowtsim does no work
    import fowtsim

    path = tmp_path / "case.yaml"
    path.write_text("kind: floating-turbine\nname: api\nduration: 20 s\ndt: 0.2 s\n"
                    "rotor: {n_radial: 10, n_azimuth: 8}\nwind: {kind: steady, mean: 12}\noutput: {plots: false}\n")
    run = fowtsim.simulate(path, tmp_path / "out")
    assert (tmp_path / "out" / "api.nc").is_file()
    assert float(run.dataset.RotSpeed.mean()) > 7.0
    with pytest.raises(AttributeError, match="no attribute 'nonsense'"):
        fowtsim.nonsense


def test_only_the_console_command_freezes_the_collectors_objects(tmp_path):
    """The ``fowtsim`` command owns its process and moves its objects out of the cyclic
    collector's passes (fowtsim.cli._freeze_imported); ``main`` called from Python, as here
    with CliRunner, leaves the caller's collector as it was."""
    import subprocess
    import sys

    case = tmp_path / "still.yaml"
    case.write_text("name: still\nduration: 2\n")
    code = """
import gc, sys
from click.testing import CliRunner
from fowtsim.cli import entry, main
case, out = sys.argv[1], sys.argv[2]
result = CliRunner().invoke(main, ["run", case, "--out", out + "/a"])
assert result.exit_code == 0, result.output
print("frozen", gc.get_freeze_count())
sys.argv = ["fowtsim", "run", case, "--out", out + "/b"]
try:
    entry()
except SystemExit as stop:
    assert stop.code in (0, None), stop.code
print("frozen", gc.get_freeze_count())
"""
    done = subprocess.run([sys.executable, "-c", code, str(case), str(tmp_path)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    from_python, from_command = (int(line.split()[1]) for line in done.stdout.splitlines()
                                 if line.startswith("frozen "))
    assert from_python == 0 and from_command > 10000
    assert (tmp_path / "b" / "still.nc").exists()
