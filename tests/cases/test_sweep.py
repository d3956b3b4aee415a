"""Sweeps: expansion of rows and matrix, validation before running, Dask and serial runs
with per-case files, resume, and failures recorded without stopping the sweep.
Kind: behaviour of the runner (the physics is checked elsewhere)."""

from __future__ import annotations

import csv
import json

import numpy as np
import pytest
import xarray as xr
from click.testing import CliRunner

from fowtsim import open_sweep
from fowtsim.cases.sweep import load_sweep, run_sweep
from fowtsim.cli import main
from fowtsim.io.errors import InputFileError

SWEEP = """kind: sweep
name: tiny
base:
  kind: floating-turbine
  duration: 20 s
  dt: 0.2 s
  rotor: {n_radial: 10, n_azimuth: 8}
  wind: {kind: steady, mean: 12}
  output: {plots: false}
rows:
  - {wind.mean: 9}
  - {wind.mean: 14, waves.kind: regular, waves.height: 2.0, waves.period: 9.0}
matrix:
  control.strategy: [baseline, modified]
"""


def test_rows_and_matrix_expand_into_validated_cases(tmp_path):
    path = tmp_path / "tiny.yaml"
    path.write_text(SWEEP)
    _, cases = load_sweep(path)
    assert [c.name for c in cases] == ["tiny_mean9_baseline", "tiny_mean9_modified", "tiny_mean14_regular_height2"
                                       "_period9_baseline", "tiny_mean14_regular_height2_period9_modified"]
    assert cases[2].case.waves.height == 2.0 and cases[2].case.wind.mean == 14.0
    assert cases[1].case.control.strategy == "modified" and cases[1].case.name == "tiny_mean9_modified"


def test_a_bad_value_names_the_case_before_anything_runs(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(SWEEP.replace("[baseline, modified]", "[baseline, pid]"))
    with pytest.raises(InputFileError, match="tiny_mean9_pid.*control.strategy"):
        load_sweep(path)
    path.write_text(SWEEP.replace("kind: sweep\n", "kind: sweep\nfoo: 1\n"))
    with pytest.raises(InputFileError, match="foo: unknown key"):
        load_sweep(path)


def test_dask_sweep_writes_each_case_resumes_and_records_failures(tmp_path):
    path = tmp_path / "tiny.yaml"
    # the third row has no mooring and a 50 MN push: the platform runs away
    adrift = "  - {wind.mean: 9}\n  - {mooring.model: none, external_load.fx: 50000000, duration: 4000}\n"
    path.write_text(SWEEP.replace("  - {wind.mean: 9}\n", adrift).replace("[baseline, modified]", "[modified]"))
    _, cases = load_sweep(path)
    out = tmp_path / "out"
    result = run_sweep(cases, out, workers=2)
    assert sorted(result.ran) == ["tiny_mean14_regular_height2_period9_modified", "tiny_mean9_modified"]
    assert list(result.failed) == ["tiny_none_fx5e+07_duration4000_modified"]
    assert "unstable at t =" in result.failed["tiny_none_fx5e+07_duration4000_modified"]
    for name in result.ran:
        assert (out / f"{name}.nc").is_file() and (out / f"{name}_statistics.csv").is_file()
    with open(out / "sweep_summary.csv") as fh:
        rows = {r["case"]: r for r in csv.DictReader(fh)}
    assert rows["tiny_mean9_modified"]["status"] == "ok"
    assert rows["tiny_none_fx5e+07_duration4000_modified"]["status"].startswith("failed")
    assert float(rows["tiny_mean9_modified"]["RotSpeed_mean"]) < float(rows[
        "tiny_mean14_regular_height2_period9_modified"]["RotSpeed_mean"])
    # the folder as one Dataset over its varied keys, with provenance in every run's file
    ds = open_sweep(out)
    assert list(ds.case.values) == [c.name for c in cases] and ds.sizes["time"] == 101
    ok, bad = ds.sel(case="tiny_mean9_modified"), ds.sel(case="tiny_none_fx5e+07_duration4000_modified")
    assert float(ok["wind.mean"]) == 9.0 and np.isnan(float(bad["wind.mean"]))
    assert str(bad.status.values).startswith("failed") and np.isnan(float(bad.RotSpeed_mean))
    assert float(ok.RotSpeed_mean) == pytest.approx(float(rows["tiny_mean9_modified"]["RotSpeed_mean"]))
    assert ds.PtfmPitch.dims == ("case", "time") and np.isnan(bad.PtfmPitch.values).all()
    with xr.open_dataset(out / "tiny_mean9_modified.nc") as run:
        assert run.attrs["fowtsim_version"] and run.attrs["numba_version"] and "created_utc" in run.attrs
        recorded = json.loads(run.attrs["strategy_json"])  # what the strategy resolved to
        assert recorded["name"] == "modified" and recorded["k_tau"] is True and recorded["pitch_kp_min"] is None
        assert np.array_equal(run.PtfmPitch.values, ok.PtfmPitch.values)
    stamp = (out / "tiny_mean9_modified.nc").stat().st_mtime_ns
    again = run_sweep(cases, out, serial=True)
    assert again.ran == [] and len(again.skipped) == 2
    assert list(again.failed_before) == ["tiny_none_fx5e+07_duration4000_modified"]  # failed, not "done"
    assert (out / "tiny_mean9_modified.nc").stat().st_mtime_ns == stamp
    # asked to retry, only the failed case runs again (and fails again)
    retry = run_sweep(cases, out, serial=True, retry_failed=True)
    assert list(retry.failed) == ["tiny_none_fx5e+07_duration4000_modified"] and len(retry.skipped) == 2
    # the sweep file edited since (same case names, another duration): its results are not
    # taken for the new cases' (issue 16)
    path.write_text(path.read_text().replace("duration: 20 s", "duration: 30 s"))
    _, edited = load_sweep(path)
    with pytest.raises(InputFileError, match="different case under the name tiny_mean9_modified: duration"):
        run_sweep(edited, out, serial=True)


def test_results_of_a_strategy_whose_default_changed_since_are_not_taken(tmp_path, monkeypatch):
    """A named strategy's default changed since a run (no key of the case file changed): its
    results are refused on resume, whether the run recorded the parameters it resolved to
    or ran before runs recorded them (compared with the strategies as they were then)."""
    from dataclasses import replace

    import fowtsim.control.strategies as strategies
    from fowtsim.cases.sweep import check_same_case
    from fowtsim.cases.turbine_setup import strategy_meta

    path = tmp_path / "tiny.yaml"
    path.write_text(SWEEP)
    _, cases = load_sweep(path)
    case = next(c for c in cases if c.name == "tiny_mean9_modified")
    folders = {"recorded": tmp_path / "recorded", "before records": tmp_path / "before"}
    for kind, folder in folders.items():
        folder.mkdir()
        attrs = {"case_json": case.case.model_dump_json()}
        if kind == "recorded":
            attrs.update(strategy_meta(case.case.control))
        xr.Dataset(attrs=attrs).to_netcdf(folder / f"{case.name}.nc")
        check_same_case(folder, case)  # today's defaults: the same case
    monkeypatch.setitem(strategies.STRATEGIES, "modified",
                        replace(strategies.STRATEGIES["modified"], hub_velocity_washout=0.1))
    for folder in folders.values():
        with pytest.raises(InputFileError, match=r"hub_velocity_washout \(the strategy's default\) is 0.0 there "
                                                 r"and 0.1 in this sweep"):
            check_same_case(folder, case)


def test_sweep_command_dry_run_and_serial_run(tmp_path):
    path = tmp_path / "tiny.yaml"
    row = "  - {wind.mean: 14, waves.kind: regular, waves.height: 2.0, waves.period: 9.0}\n"
    path.write_text(SWEEP.replace(row, "").replace("[baseline, modified]", "[baseline]"))
    out = tmp_path / "o"
    dry = CliRunner().invoke(main, ["sweep", str(path), "--out", str(out), "--dry-run"])
    assert dry.exit_code == 0 and "tiny_mean9_baseline" in dry.output and "to run" in dry.output
    run = CliRunner().invoke(main, ["sweep", str(path), "--out", str(out), "--serial"])
    assert run.exit_code == 0, run.output
    assert "1 ran, 0 already done, 0 failed" in run.output
    dry = CliRunner().invoke(main, ["sweep", str(path), "--out", str(out), "--dry-run"])
    assert "done" in dry.output


def test_local_workers_keep_the_memory_they_free(monkeypatch):
    """Dask's worker environment (one BLAS thread) plus glibc's settings that keep freed
    memory in the worker; FOWTSIM_WORKER_MEMORY=return gives Dask's own back."""
    import dask
    import distributed

    from fowtsim.cases.sweep import _worker_environ

    assert distributed.__version__
    dasks = dict(dask.config.get("distributed.nanny.pre-spawn-environ"))
    monkeypatch.delenv("FOWTSIM_WORKER_MEMORY", raising=False)
    kept = _worker_environ()
    assert kept["MALLOC_MMAP_MAX_"] == 0 and kept["MALLOC_TRIM_THRESHOLD_"] >= 1 << 40
    assert kept["OPENBLAS_NUM_THREADS"] == dasks["OPENBLAS_NUM_THREADS"] == 1
    monkeypatch.setenv("FOWTSIM_WORKER_MEMORY", "return")
    assert _worker_environ() == dasks


def test_turbulence_stored_before_the_smooth_period_is_not_taken_for_todays(tmp_path):
    """A turbulent case stored without ``wind.period`` was made with generator version 1's
    exact period: today's default (smooth) is another field, so a resumed sweep refuses it,
    and the same case with ``period: exact`` takes it."""
    import json

    from fowtsim.cases.schema import parse_case
    from fowtsim.cases.sweep import SweepCase, check_same_case

    data = {"kind": "floating-turbine", "name": "gusty", "duration": 20.0, "dt": 0.2,
            "wind": {"kind": "turbulent", "mean": 12.0}}
    stored = json.loads(parse_case(data).model_dump_json())
    del stored["wind"]["period"]  # as a case was written before the key existed
    (tmp_path / "gusty_failed.json").write_text(json.dumps({"case_json": json.dumps(stored)}))
    with pytest.raises(InputFileError, match="under the name gusty: wind.period is 'exact' there and "
                                             "'smooth' in this sweep"):
        check_same_case(tmp_path, SweepCase("gusty", {}, parse_case(data)))
    exact = {**data, "wind": {**data["wind"], "period": "exact"}}
    check_same_case(tmp_path, SweepCase("gusty", {}, parse_case(exact)))
