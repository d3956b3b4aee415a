"""Case schema (bad input names the key) and the `fowtsim run` / `fowtsim decay`
commands writing what the issue names. Kind: regression and bad input."""

from __future__ import annotations

import csv

import numpy as np
import pytest
import xarray as xr
from click.testing import CliRunner

from fowtsim.cases.schema import load_case, parse_case
from fowtsim.cli import main
from fowtsim.io.errors import InputFileError


@pytest.mark.parametrize("data, key, message", [
    ({"wave": {"kind": "still"}}, "wave", "unknown key"),
    ({"waves": {"kind": "regular", "height": 2, "period": 10, "colour": "blue"}}, "waves.colour", "unknown key"),
    ({"waves": {"kind": "regular", "height": -1.0, "period": 10}}, "waves", "height must be >= 0"),
    ({"waves": {"kind": "regular", "height": 1.0, "period": 0}}, "waves", "period must be > 0"),
    ({"waves": {"kind": "jonswap", "hs": 3.0}}, "waves", "tp is required"),
    ({"waves": {"kind": "regular", "height": "2 s", "period": 10}}, "waves.height", "not a length unit"),
    ({"duration": "10 m"}, "duration", "not a time unit"),
    ({"duration": -5}, "duration", "greater than 0"),
    ({"mooring": {"model": "chain"}}, "mooring.model", "quasi-static"),
    ({"hydro": {"drag": "morison"}}, "hydro.drag", "members"),
])
def test_bad_cases_name_the_key(data, key, message):
    with pytest.raises(InputFileError) as err:
        parse_case(data, "case.yaml")
    assert key in str(err.value) and message in str(err.value)


def test_units_are_converted():
    case = parse_case({"duration": "1 h", "waves": {"kind": "regular", "height": "250 cm",
                                                     "period": "10 s", "heading": "0.5 rad"}})
    assert case.duration == 3600.0 and case.waves.height == 2.5
    assert case.waves.heading == pytest.approx(np.rad2deg(0.5))
    assert case.time_step == pytest.approx(0.05)  # T / 200


def test_depth_below_the_draft_is_rejected(tmp_path):
    path = tmp_path / "shallow.yaml"
    path.write_text("name: shallow\nwater_depth: 15 m\nduration: 10\n")
    result = CliRunner().invoke(main, ["run", str(path), "--out", str(tmp_path / "o")])
    assert result.exit_code == 2
    assert "water_depth" in result.output and "draft" in result.output


def test_missing_case_file():
    with pytest.raises(InputFileError, match="not found"):
        load_case("no-such-case.yaml")


def test_run_writes_series_statistics_and_plot(tmp_path):
    path = tmp_path / "reg.yaml"
    path.write_text("name: reg\nduration: 60 s\nwaves: {kind: regular, height: 2 m, period: 10 s, ramp: 20 s}\n"
                    "mass: paper-table1\n")
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["run", str(path), "--out", str(out)])
    assert result.exit_code == 0, result.output
    ds = xr.open_dataset(out / "reg.nc")
    for name in ("PtfmSurge", "PtfmSway", "PtfmHeave", "PtfmRoll", "PtfmPitch", "PtfmYaw",
                 "Wave1Elev", "FairTen1", "FairTen2", "FairTen3"):
        assert name in ds and ds[name].attrs["units"]
    assert ds.time.values[-1] == pytest.approx(60.0) and ds.attrs["case"] == "reg"
    assert float(ds.Wave1Elev.max()) == pytest.approx(1.0, rel=0.01)
    with open(out / "reg_statistics.csv") as fh:
        rows = {r["channel"]: r for r in csv.DictReader(fh)}
    assert float(rows["FairTen1"]["mean"]) > 2000
    assert (out / "reg.png").stat().st_size > 10_000


def test_decay_writes_natural_frequencies(tmp_path):
    out = tmp_path / "decay"
    result = CliRunner().invoke(main, ["decay", "--dof", "pitch", "--dof", "heave", "--dt", "0.1",
                                       "--out", str(out)])
    assert result.exit_code == 0, result.output
    with open(out / "natural_frequencies.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert [r["dof"] for r in rows] == ["pitch", "heave"]
    assert set(rows[0]) == {"dof", "frequency_hz", "period_s", "damping_ratio"}
    assert float(rows[0]["frequency_hz"]) == pytest.approx(0.036, rel=0.05)
    assert (out / "decay.png").is_file()


def test_examples_validate():
    from pathlib import Path

    examples = sorted((Path(__file__).parents[2] / "examples").rglob("*.yaml"))
    assert len([p for p in examples if "fixed_table2" in str(p)]) == 12  # Table 2: 6 speeds x HH/RA
    assert len(examples) >= 16
    from fowtsim.cases.sweep import load_sweep

    for path in examples:
        if "sweeps" in path.parts:
            assert load_sweep(path)[1]  # every expanded case validates
        else:
            load_case(path)


def test_an_unstable_run_stops_with_the_time_and_keeps_earlier_results(tmp_path):
    out = tmp_path / "out"
    out.mkdir()
    (out / "push.nc").write_bytes(b"earlier result")
    path = tmp_path / "push.yaml"
    # no mooring: a steady 10 MN push drives the platform past any sensible offset
    path.write_text("name: push\nduration: 1200 s\ndt: 0.2\nexternal_load: {fx: 10 MN, ramp: 10 s}\n"
                    "mooring: {model: none}\noutput: {plots: false}\n")
    result = CliRunner().invoke(main, ["run", str(path), "--out", str(out)])
    assert result.exit_code == 2
    assert "unstable at t =" in result.output
    assert (out / "push.nc").read_bytes() == b"earlier result"
    partial = xr.open_dataset(out / "push_failed.nc")
    assert partial.time.values[-1] < 1200.0


def test_fixed_turbine_cases_run_and_summarise(tmp_path):
    cases = []
    for signal in ("hub", "rotor_average"):
        path = tmp_path / f"fixed_{signal}.yaml"
        path.write_text(f"kind: fixed-turbine\nname: f-{signal}\nduration: 40 s\ndt: 0.1 s\n"
                        f"rotor: {{n_radial: 20, n_azimuth: 12}}\n"
                        f"wind: {{kind: turbulent, mean: 15 m/s, ti: 0.1, seed: 3}}\n"
                        f"control: {{strategy: modified, wind_signal: {signal}, parameters: {{max_pitch_rate: 8}}}}\n"
                        "output: {plots: false, statistics_after: 10 s}\n")
        cases.append(str(path))
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["run", *cases, "--out", str(out)])
    assert result.exit_code == 0, result.output
    ds = xr.open_dataset(out / "f-hub.nc")
    for name in ("RotSpeed", "BldPitch1", "GenTq", "GenPwr", "RtFldFxh", "Wind1VelX", "RAwind"):
        assert name in ds and ds[name].attrs["units"]
    assert ds.attrs["strategy"] == "modified" and ds.attrs["wind_signal"] == "hub"
    with open(out / "summary.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert [r["wind_signal"] for r in rows] == ["hub", "rotor_average"]
    assert (out / "fig11_statistics.png").is_file()


@pytest.mark.parametrize("data, message", [
    ({"kind": "fixed-turbine"}, "wind"),
    ({"kind": "fixed-turbine", "wind": {"kind": "steady", "mean": -3}}, "wind.mean must be > 0"),
    ({"kind": "fixed-turbine", "wind": {"kind": "turbulent", "mean": 10, "ti": 1.5}}, "wind.ti"),
    ({"kind": "fixed-turbine", "wind": {"kind": "steady", "mean": 10}, "control": {"strategy": "pid"}},
     "control.strategy"),
    ({"kind": "fixed-turbine", "wind": {"kind": "steady", "mean": 10}, "control": {"strategy": "python"}},
     "control.python"),
    ({"kind": "fixed-turbine", "wind": {"kind": "turbulent", "mean": 10, "period": "prime"}}, "wind.period"),
    ({"kind": "fixed-turbine", "wind": {"kind": "steady", "mean": 10, "period": "exact"}},
     "wind.period applies to turbulent wind, not to wind.kind = steady"),
    ({"kind": "rocket"}, "kind"),
])
def test_bad_fixed_cases_name_the_key(data, message):
    with pytest.raises(InputFileError, match=message):
        parse_case(data, "case.yaml")


def test_negative_omega_des_in_a_case_is_rejected(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text("kind: fixed-turbine\nduration: 10\nwind: {kind: steady, mean: 12}\n"
                    "control: {strategy: baseline, parameters: {pitch_omega: -0.04}}\n")
    result = CliRunner().invoke(main, ["run", str(path), "--out", str(tmp_path / "o")])
    assert result.exit_code == 2 and "pitch_omega must be positive" in result.output
