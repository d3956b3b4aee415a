"""Floating-turbine case files: validation, a run through the CLI with its summary, an
unstable run that keeps earlier results, and ROSCO and MoorDyn in the coupled loop.
Kinds: behaviour (the paper's Table 5 ordering), regression of the interfaces."""

from __future__ import annotations

import csv

import numpy as np
import pytest
import xarray as xr
from click.testing import CliRunner

from fowtsim.cases.schema import parse_case
from fowtsim.cli import main
from fowtsim.io.errors import InputFileError

COARSE = "rotor: {n_radial: 20, n_azimuth: 12}\n"


def _case(tmp_path, name, body):
    path = tmp_path / f"{name}.yaml"
    path.write_text(f"kind: floating-turbine\nname: {name}\n{COARSE}{body}")
    return str(path)


def test_floating_cases_run_and_summarise(tmp_path):
    """Regular waves at 12 m/s (Table 5): the modified strategy keeps the pitch response at
    wave frequency and the rotor speed steadier than the conventional controller."""
    body = ("mass: paper-table1\nduration: 500 s\ndt: 0.1 s\nwaves: {kind: regular, height: 5 m, period: 10 s, "
            "ramp: 100 s}\nwind: {kind: steady, mean: 12 m/s}\nthrust_ramp: 100 s\n"
            "output: {plots: false, statistics_after: 300 s}\n")
    cases = [_case(tmp_path, s, body + f"control: {{strategy: {s}}}\n") for s in ("conventional", "modified")]
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["run", *cases, "--out", str(out)])
    assert result.exit_code == 0, result.output
    ds = xr.open_dataset(out / "modified.nc")
    for name in ("PtfmSurge", "PtfmPitch", "RotSpeed", "BldPitch1", "GenTq", "GenPwr", "RtFldFxh", "Wind1VelX",
                 "RAwind", "HubTVxi", "RelWindX", "FairTen1", "Wave1Elev"):
        assert name in ds and ds[name].attrs["units"], name
    assert ds.attrs["strategy"] == "modified"
    with open(out / "floating_summary.csv") as fh:
        rows = {r["strategy"]: r for r in csv.DictReader(fh)}
    conv, mod = rows["conventional"], rows["modified"]
    assert float(mod["PtfmPitch_std"]) < 0.6 < float(conv["PtfmPitch_std"])
    assert float(mod["RotSpeed_std"]) < 0.5 * float(conv["RotSpeed_std"])
    assert float(mod["overspeed_ratio"]) < float(conv["overspeed_ratio"])
    assert (out / "floating_statistics.png").is_file()


@pytest.mark.parametrize("data, message", [
    ({"kind": "floating-turbine"}, "wind"),
    ({"kind": "floating-turbine", "wind": {"kind": "steady", "mean": 12}, "thrust_ramp": -5}, "thrust_ramp"),
    ({"kind": "floating-turbine", "wind": {"kind": "steady", "mean": 12}, "waves": {"kind": "regular", "height": -1,
                                                                                   "period": 10}}, "waves.height"),
    ({"kind": "floating-turbine", "wind": {"kind": "steady", "mean": 12}, "tower": 3}, "tower: unknown key"),
    # control.parameters are typed when the case is read (not when a sweep's cases run)
    ({"kind": "floating-turbine", "wind": {"kind": "steady", "mean": 12},
      "control": {"strategy": "modified", "parameters": {"pitch_omgea": 0.04}}},
     r"control: parameters.pitch_omgea: unknown parameter of strategy 'modified' \(known: constant_k_beta"),
    ({"kind": "floating-turbine", "wind": {"kind": "steady", "mean": 12},
      "control": {"strategy": "modified", "parameters": {"pitch_omega": "0.04 m/s"}}},
     r"parameters.pitch_omega: expected a number in rad/s or with one of the units rad/s, deg/s, Hz, "
     r"got '0.04 m/s'"),
    ({"kind": "floating-turbine", "wind": {"kind": "steady", "mean": 12},
      "control": {"strategy": "detuned", "parameters": {"relative_wind": "yes"}}}, "expected true or false"),
    ({"kind": "floating-turbine", "wind": {"kind": "steady", "mean": 12},
      "control": {"strategy": "modified", "parameters": {"hub_velocity_filter": 0.0}}},
     "hub_velocity_filter must be positive, got 0.0"),
    ({"kind": "floating-turbine", "wind": {"kind": "steady", "mean": 12},
      "control": {"strategy": "modified", "parameters": {"hub_velocity_washout": "-0.1 Hz"}}},
     r"hub_velocity_washout must be zero \(none\) or positive, got -0.628"),
    ({"kind": "floating-turbine", "wind": {"kind": "steady", "mean": 12},
      "control": {"strategy": "modified", "parameters": {"pitch_kp_min": "0 rad/s"}}},
     r"parameters.pitch_kp_min: expected a number in s or with one of the units s, got '0 rad/s'"),
])
def test_bad_floating_cases_name_the_key(data, message):
    with pytest.raises(InputFileError, match=message):
        parse_case(data, "case.yaml")


def test_an_unstable_floating_run_stops_and_keeps_earlier_results(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "adrift.nc").write_bytes(b"earlier result")
    # no mooring: the rotor's thrust pushes the platform away until it runs off
    path = _case(tmp_path, "adrift", "duration: 3000 s\ndt: 0.2 s\nwind: {kind: steady, mean: 11 m/s}\n"
                                     "mooring: {model: none}\noutput: {plots: false}\n")
    result = CliRunner().invoke(main, ["run", path, "--out", str(out)])
    assert result.exit_code == 2
    assert "unstable at t =" in result.output and "runaway platform state" in result.output
    assert (out / "adrift.nc").read_bytes() == b"earlier result"
    partial = xr.open_dataset(out / "adrift_failed.nc")
    assert 0 < partial.time.values[-1] < 3000.0
    assert abs(partial.PtfmSurge.values[-1]) > 1000.0


def test_rosco_runs_the_floating_turbine(tmp_path):
    from fowtsim.cases.floating_runs import run_floating_case

    case = parse_case({"kind": "floating-turbine", "name": "rosco", "duration": 300.0, "dt": 0.05,
                       "rotor": {"n_radial": 20, "n_azimuth": 12}, "wind": {"kind": "steady", "mean": 14.0},
                       "control": {"strategy": "rosco", "wind_signal": "hub"}, "output": {"plots": False}})
    ds = run_floating_case(case).dataset
    late = ds.sel(time=slice(200, None))
    assert float(late.RotSpeed.mean()) == pytest.approx(7.56, rel=0.01)
    assert float(late.GenPwr.mean()) == pytest.approx(15000.0, rel=0.02)
    assert float(late.PtfmPitch.std()) < 0.3  # ROSCO's floating feedback keeps it stable
    assert float(late.BldPitch1.mean()) > 5.0


def test_moordyn_lines_in_the_coupled_loop_agree_with_the_catenaries(tmp_path):
    from fowtsim.cases.floating_runs import run_floating_case

    runs = {}
    for model in ("quasi-static", "moordyn"):
        case = parse_case({"kind": "floating-turbine", "name": model, "duration": 60.0, "dt": 0.05,
                           "rotor": {"n_radial": 20, "n_azimuth": 12}, "wind": {"kind": "steady", "mean": 10.0},
                           "control": {"strategy": "modified"}, "mooring": {"model": model},
                           "output": {"plots": False}})
        runs[model] = run_floating_case(case).dataset
    qs, md = runs["quasi-static"], runs["moordyn"]
    # both start in the static equilibrium under the rotor loads and stay near it
    assert float(md.PtfmSurge[-1]) == pytest.approx(float(qs.PtfmSurge[-1]), abs=0.3)
    assert float(md.PtfmPitch[-1]) == pytest.approx(float(qs.PtfmPitch[-1]), abs=0.1)
    np.testing.assert_allclose(md.FairTen1.values[-1], qs.FairTen1.values[-1], rtol=0.03)


def test_a_windio_turbine_runs_on_the_platform():
    """Any windIO turbine: the IEA 15 MW read from windIO's own YAML on VolturnUS-S."""
    from fowtsim.cases.floating_runs import run_floating_case

    case = parse_case({"kind": "floating-turbine", "name": "windio", "turbine": "IEA-15-240-RWT-windio",
                       "duration": 200.0, "dt": 0.1, "rotor": {"n_radial": 20, "n_azimuth": 12},
                       "wind": {"kind": "steady", "mean": 14.0}, "control": {"strategy": "modified"},
                       "output": {"plots": False}})
    ds = run_floating_case(case).dataset
    assert ds.attrs["turbine"] != ""
    late = ds.sel(time=slice(100, None))
    assert float(late.RotSpeed.mean()) == pytest.approx(7.56, rel=0.01)
    assert float(late.GenPwr.mean()) == pytest.approx(15000.0 * 0.998, rel=0.01)
    assert 1.5 < float(late.PtfmPitch.mean()) < 4.0 and float(late.PtfmPitch.std()) < 0.2


def test_strategy_parameters_take_units():
    """A bare number is in the key's case-file unit; a string may carry a unit."""
    from fowtsim.cases.schema import strategy_overrides

    bare = strategy_overrides("modified", {"max_pitch_rate": 8.0, "constant_k_beta": 3.54, "pitch_omega": 0.04})
    written = strategy_overrides("modified", {"max_pitch_rate": "8 deg/s", "constant_k_beta": "3.54 deg/(m/s)",
                                              "pitch_omega": "0.04 rad/s"})
    assert bare == written
    assert bare["max_pitch_rate"] == pytest.approx(np.deg2rad(8.0), rel=1e-15)
    assert strategy_overrides("modified", {"wind_filter": "0.1 Hz"})["wind_filter"] == pytest.approx(0.2 * np.pi)
    assert strategy_overrides("modified", {"max_pitch_rate": "0.1 rad/s"})["max_pitch_rate"] == 0.1
