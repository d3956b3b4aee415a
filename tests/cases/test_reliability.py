"""Bad input named, never a wrong result that looks finished (issue 16; behaviour): case
files that are binary, empty or hold non-finite numbers, negative seeds, impossible wind
speeds, a folder given as a file, harmonic motions that mean nothing, sweeps with failed
cases (exit status, 'failed' on re-run and in --dry-run) and two sweeps into one folder."""

from __future__ import annotations

import json
import re
import multiprocessing as mp
import time
from pathlib import Path

import numpy as np
import pytest
import yaml
from click.testing import CliRunner

from fowtsim.cases.runner import simulate as fowtsim_simulate
from fowtsim.cases.schema import load_case
from fowtsim.cases.sweep import SweepCase, expand_sweep, folder_lock, run_sweep, Sweep
from fowtsim.cli import main
from fowtsim.errors import ModelError
from fowtsim.io.errors import InputFileError, NoSpaceError
from fowtsim.io.turbsim import read_bts
from fowtsim.sim.floating import harmonic_motion

PLATFORM = {"kind": "platform", "name": "p", "duration": "20 s", "dt": "0.1 s",
            "waves": {"kind": "regular", "height": "2 m", "period": "10 s"}, "output": {"plots": False}}


def _write(tmp_path: Path, data, name: str = "case.yaml") -> Path:
    p = tmp_path / name
    p.write_text(yaml.safe_dump(data))
    return p


def _no_results(folder: Path) -> bool:
    """Nothing that looks finished (a failed run's partial series is ``NAME_failed.nc``)."""
    if not folder.exists():
        return True
    finished = [p for p in folder.glob("*.nc") if not p.name.endswith("_failed.nc")]
    return not finished and not any(folder.glob("*_statistics.csv"))


def test_a_binary_case_file_is_named_not_a_traceback(tmp_path):
    p = tmp_path / "garbage.yaml"
    p.write_bytes(bytes(range(256)) * 4)
    result = CliRunner().invoke(main, ["run", str(p), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2
    assert "garbage.yaml" in result.output and "not a text (UTF-8) file" in result.output
    assert "Traceback" not in result.output and _no_results(tmp_path / "out")


def test_an_empty_case_file_is_an_error_not_a_default_run(tmp_path):
    p = tmp_path / "empty.yaml"
    p.write_text("# nothing here\n")
    with pytest.raises(InputFileError, match="empty.yaml.*is empty"):
        load_case(p)
    result = CliRunner().invoke(main, ["run", str(p), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2 and _no_results(tmp_path / "out")


@pytest.mark.parametrize("key, value", [("duration", ".inf"), ("dt", ".nan"), ("initial.pitch", ".nan"),
                                        ("waves.height", "-.inf")])
def test_non_finite_numbers_are_refused_naming_the_key(tmp_path, key, value):
    text = yaml.safe_dump(PLATFORM)
    data = yaml.safe_load(text)
    node = data
    *parents, leaf = key.split(".")
    for k in parents:
        node = node.setdefault(k, {})
    node[leaf] = "@@"
    p = tmp_path / "case.yaml"
    p.write_text(yaml.safe_dump(data).replace("'@@'", value))
    with pytest.raises(InputFileError) as err:
        load_case(p)
    assert "case.yaml" in str(err.value) and leaf in str(err.value) and "finite" in str(err.value)


@pytest.mark.parametrize("section", ["waves", "wind"])
def test_a_negative_seed_is_refused_naming_the_key(tmp_path, section):
    data = {"kind": "floating-turbine", "duration": "10 s",
            "waves": {"kind": "jonswap", "hs": "2 m", "tp": "10 s", "seed": 1},
            "wind": {"kind": "turbulent", "mean": "12 m/s", "seed": 1}}
    data[section]["seed"] = -3
    with pytest.raises(InputFileError, match=rf"{section}.seed.*greater than or equal to 0"):
        load_case(_write(tmp_path, data))


def test_a_wind_speed_no_turbine_operates_in_is_refused(tmp_path):
    data = {"kind": "floating-turbine", "duration": "10 s", "wind": {"kind": "steady", "mean": "95 m/s"}}
    with pytest.raises(InputFileError, match=r"wind.mean.*less than or equal to 50"):
        load_case(_write(tmp_path, data))
    result = CliRunner().invoke(main, ["wind", "--mean", "95", "--out", str(tmp_path / "wind")])
    assert result.exit_code == 2 and "--mean" in result.output and "50" in result.output
    assert not (tmp_path / "wind").exists()


def test_a_folder_given_for_a_bts_file_says_so(tmp_path):
    folder = tmp_path / "field.bts"
    folder.mkdir()
    with pytest.raises(InputFileError, match="field.bts.*is a folder, not a TurbSim .bts file"):
        read_bts(folder)


@pytest.mark.parametrize("kwargs, match", [
    ({"amplitude": -1.0}, "amplitude"), ({"amplitude": float("nan")}, "amplitude"), ({"dt": 0.0}, "dt"),
    ({"n_steps": -5}, "n_steps"), ({"frequency": float("inf")}, "frequency")])
def test_a_harmonic_motion_that_means_nothing_is_refused(kwargs, match):
    args = {"dof": "surge", "amplitude": 1.0, "frequency": 0.1, "n_steps": 100, "dt": 0.05, **kwargs}
    with pytest.raises(ModelError, match=match):
        harmonic_motion(**args)


def _failing_sweep(tmp_path: Path) -> Path:
    # no mooring and a 50 MN push: valid, and the platform runs away at run time
    sweep = {"kind": "sweep", "name": "s", "base": {**PLATFORM, "mooring": {"model": "none"}, "duration": "4000 s",
                                                     "external_load": {"fx": 5e7}},
             "rows": [{"waves.height": "1 m"}]}
    p = tmp_path / "sweep.yaml"
    p.write_text(yaml.safe_dump(sweep))
    return p


def test_a_sweep_with_a_failed_case_exits_non_zero_and_says_failed_on_rerun(tmp_path):
    sweep, out = _failing_sweep(tmp_path), tmp_path / "out"
    first = CliRunner().invoke(main, ["sweep", str(sweep), "--serial", "--out", str(out)])
    assert first.exit_code == 1, first.output
    assert "0 ran, 0 already done, 1 failed" in first.output and "unstable at t =" in first.output
    again = CliRunner().invoke(main, ["sweep", str(sweep), "--serial", "--out", str(out)])
    assert again.exit_code == 1 and "0 already done, 1 failed (1 in an earlier run" in again.output
    dry = CliRunner().invoke(main, ["sweep", str(sweep), "--dry-run", "--out", str(out)])
    assert dry.exit_code == 0 and " failed " in dry.output and " done " not in dry.output
    assert _no_results(out)


def _hold_lock(folder: str, seconds: float) -> None:
    with folder_lock(Path(folder)):
        time.sleep(seconds)


def test_a_second_sweep_into_a_running_sweeps_folder_is_refused_naming_the_holder(tmp_path):
    out = tmp_path / "out"
    holder = mp.get_context("spawn").Process(target=_hold_lock, args=(str(out), 20.0))
    holder.start()
    try:
        deadline = time.time() + 15
        while time.time() < deadline and not (out / ".fowtsim-sweep.lock").is_file():
            time.sleep(0.05)
        time.sleep(0.5)
        cases = expand_sweep(Sweep(kind="sweep", name="s", base=PLATFORM, rows=[{}]))
        with pytest.raises(InputFileError, match=rf"another sweep is running into this folder \(pid {holder.pid}"):
            run_sweep(cases, out, serial=True)
        assert _no_results(out)
    finally:
        holder.kill()
        holder.join()
    # the operating system dropped the killed holder's lock: the folder is free again
    with folder_lock(out):
        pass


def test_the_lock_file_is_not_taken_for_a_result(tmp_path):
    cases: list[SweepCase] = expand_sweep(Sweep(kind="sweep", name="s", base=PLATFORM, rows=[{}]))
    result = run_sweep(cases, tmp_path, serial=True)
    assert result.ran == [cases[0].name]
    rows = (tmp_path / "sweep_summary.csv").read_text().splitlines()
    assert len(rows) == 2 and json.dumps(rows).count("ok") == 1
    assert np.isfinite(float(rows[1].split(",")[-1]))


def test_an_unstable_run_names_the_dof_its_value_and_the_limit(tmp_path):
    """The runaway platform (no mooring, a 50 MN push) says which DOF left its bound and
    when, and its partial series carries the failure as attributes."""
    import xarray as xr

    data = {**PLATFORM, "name": "adrift", "mooring": {"model": "none"}, "duration": "4000 s",
            "external_load": {"fx": 5e7}}
    result = CliRunner().invoke(main, ["run", str(_write(tmp_path, data)), "--out", str(tmp_path / "out")])
    assert result.exit_code != 0
    message = " ".join(result.output.split())
    found = re.search(r"unstable at t = ([\d.]+) s: .*beyond the runaway limit: surge \(\|([\d.e+]+)\| > "
                                    r"2000 m\)", message)
    assert found, message
    assert float(found.group(2)) > 2000.0
    with xr.open_dataset(tmp_path / "out" / "adrift_failed.nc") as ds:
        assert ds.attrs["status"].startswith("failed: simulation unstable")
        assert ds.attrs["failure_time_s"] == pytest.approx(float(found.group(1)), abs=1e-3)
    assert _no_results(tmp_path / "out")


def test_a_step_too_coarse_for_the_waves_is_refused_naming_the_limit(tmp_path):
    data = {**PLATFORM, "dt": "2.5 s", "duration": "100 s"}
    with pytest.raises(InputFileError, match=r"case.yaml.*dt 2.5 s is coarser than the wave period / 20 = 0.5 s"):
        load_case(_write(tmp_path, data))
    load_case(_write(tmp_path, {**data, "dt": "0.5 s"}))  # the limit itself is allowed


def test_platform_dofs_that_are_not_dofs_or_repeat_are_refused_naming_the_key(tmp_path):
    with pytest.raises(InputFileError, match=r"case.yaml.*dofs.*'surge'"):
        load_case(_write(tmp_path, {**PLATFORM, "dofs": ["surge", "rol"]}))
    with pytest.raises(InputFileError, match=r"case.yaml.*dofs must be distinct"):
        load_case(_write(tmp_path, {**PLATFORM, "dofs": ["pitch", "pitch"]}))
    held = fowtsim_simulate(load_case(_write(tmp_path, {**PLATFORM, "dofs": ["surge", "heave", "pitch"]})))
    assert np.all(held.dataset.PtfmRoll.values == 0.0) and np.ptp(held.dataset.PtfmPitch.values) > 0.01


def test_a_water_depth_the_mooring_does_not_reach_is_refused(tmp_path):
    data = {**PLATFORM, "water_depth": "25 m"}
    result = CliRunner().invoke(main, ["run", str(_write(tmp_path, data)), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2
    text = " ".join(result.output.split())
    assert "case.yaml" in text and "water_depth 25 m does not match the mooring" in text and "200 m deep" in text
    assert _no_results(tmp_path / "out")


@pytest.mark.parametrize("key, value, match", [
    ("PC_MaxPit", "-0.5", "PC_MinPit: the minimum pitch 0 rad is not below PC_MaxPit -0.5 rad"),
    ("VS_GenEff", "250.0", "VS_GenEff: generator efficiency in percent must be within 0-100, got 250"),
    ("VS_RtTq", "-1.0", "VS_RtTq: must be positive, got -1")])
def test_a_discon_with_impossible_values_is_refused_naming_file_and_key(tmp_path, key, value, match):
    from fowtsim.io.turbines import umaine_semi_dir

    original = umaine_semi_dir() / "IEA-15-240-RWT-UMaineSemi_DISCON.IN"
    lines = original.read_text().splitlines()
    edited = [f"{value}      ! {key}  - edited" if re.match(rf"\S+\s+!\s*{key}\b", line) else line for line in lines]
    assert edited != lines
    discon = tmp_path / "bad_DISCON.IN"
    discon.write_text("\n".join(edited) + "\n")
    data = {"kind": "floating-turbine", "name": "r", "duration": "10 s", "wind": {"kind": "steady", "mean": "12 m/s"},
            "control": {"strategy": "rosco", "discon": str(discon)}, "output": {"plots": False}}
    result = CliRunner().invoke(main, ["run", str(_write(tmp_path, data)), "--out", str(tmp_path / "out")])
    assert result.exit_code == 2, result.output
    assert "bad_DISCON.IN" in result.output and match in " ".join(result.output.split())
    assert _no_results(tmp_path / "out")


@pytest.mark.parametrize("length, match", [
    ("500.0", r"line 1: the unstretched length 500 m is shorter than the straight anchor-fairlead distance 8\d\d(\.\d+)? m"),
    ("-850.0", "line 1: the unstretched length must be positive, got -850 m")])
def test_a_moordyn_line_that_cannot_hang_is_refused_naming_file_line_and_lengths(tmp_path, length, match):
    from fowtsim.io.moordyn_input import read_moordyn_input
    from fowtsim.io.turbines import umaine_semi_dir

    text = (umaine_semi_dir() / "IEA-15-240-RWT-UMaineSemi_MoorDyn.dat").read_text().splitlines()
    start = next(i for i, line in enumerate(text) if "LINES" in line.upper() and "---" in line)
    row = start + 3  # the header, the units, then line 1
    fields = text[row].split()
    fields[4] = length
    text[row] = "  ".join(fields)
    path = tmp_path / "short_MoorDyn.dat"
    path.write_text("\n".join(text) + "\n")
    with pytest.raises(InputFileError, match=rf"short_MoorDyn.dat: UnstrLen: {match}"):
        read_moordyn_input(path)


def test_a_windio_file_that_breaks_windios_schema_is_named_with_the_key(tmp_path):
    import windIO

    from fowtsim.io.turbines import load_turbine, windio_example

    data = windIO.load_yaml(str(windio_example("IEA-15-240-RWT.yaml")))
    data["assembly"]["number_of_blades"] = "three"
    path = tmp_path / "three.yaml"
    windIO.write_yaml(data, str(path))
    with pytest.raises(InputFileError, match=r"three.yaml: does not follow windIO's turbine schema: Failed at "
                                             r"instance path `\$.assembly.number_of_blades`.*'three' is not of type"):
        load_turbine(path)


def test_an_output_folder_that_cannot_be_written_is_named_before_anything_runs(tmp_path):
    blocker = tmp_path / "results"
    blocker.write_text("a file where the folder should be\n")
    result = CliRunner().invoke(main, ["run", str(_write(tmp_path, PLATFORM)), "--out", str(blocker / "run")])
    assert result.exit_code == 2
    assert "results/run: output folder is not writable" in result.output and "Traceback" not in result.output


def test_workers_checking_one_output_folder_at_once_do_not_fail_each_other(tmp_path):
    """A sweep's workers start their first cases together and each checks the folder is
    writable; with one shared check file a worker's clean-up found it gone and its case
    failed "not writable: No such file or directory" (the first case of two sweeps of a
    full reproduce on 2026-12-25)."""
    import threading

    from fowtsim.io.results import check_writable

    errors = []

    def check_many():
        for _ in range(100):
            try:
                check_writable(tmp_path / "out")
            except Exception as exc:  # noqa: BLE001 - every failure is the finding
                errors.append(exc)

    threads = [threading.Thread(target=check_many) for _ in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert errors == []
    assert not any((tmp_path / "out").iterdir())  # and no check file left behind


def test_a_failed_write_names_the_file_and_leaves_nothing(tmp_path, monkeypatch):
    import xarray as xr

    from fowtsim.io.results import write_results

    def full_disk(self, path, *args, **kwargs):
        Path(path).write_bytes(b"half")
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(xr.Dataset, "to_netcdf", full_disk)
    target = tmp_path / "run.nc"
    with pytest.raises(NoSpaceError, match=r"run.nc: cannot write: no space left on the device \(\d+\.\d MB free\)"):
        write_results(xr.Dataset({"x": ("t", np.zeros(3))}), target)
    assert list(tmp_path.iterdir()) == []


@pytest.fixture
def small_disk(tmp_path):
    """A 3 MB tmpfs (needs the right to mount, as root in CI's container has)."""
    import shutil
    import subprocess

    folder = tmp_path / "disk"
    folder.mkdir()
    if shutil.which("mount") is None:
        pytest.skip("no mount command to make a small disk with")
    made = subprocess.run(["mount", "-t", "tmpfs", "-o", "size=3m", "tmpfs", str(folder)], capture_output=True,
                          text=True)
    if made.returncode != 0:
        pytest.skip(f"cannot mount a small tmpfs here: {made.stderr.strip() or made.returncode}")
    try:
        yield folder
    finally:
        subprocess.run(["umount", str(folder)], capture_output=True)


def test_a_sweep_onto_a_full_disk_stops_cleanly_and_resumes(tmp_path, small_disk):
    """A real full disk (a 3 MB tmpfs; each case's NetCDF is 1.65 MB): the case that
    cannot keep its results is named with the cause, leaves no result file, the sweep stops
    instead of running cases it cannot keep, its summary says which ran, failed and were
    not run, and once there is room the same command finishes the rest and nothing twice."""
    import csv
    import subprocess

    sweep = {"kind": "sweep", "name": "k", "base": {**PLATFORM, "duration": "600 s", "dt": "0.05 s"},
             "rows": [{"waves.height": h} for h in ("1 m", "2 m", "3 m", "4 m")]}
    path = _write(tmp_path, sweep, "sweep.yaml")
    out = small_disk / "out"
    result = CliRunner().invoke(main, ["sweep", str(path), "--serial", "--out", str(out)])
    assert result.exit_code == 1, result.output
    assert "Traceback" not in result.output
    assert "k_2 m.nc: cannot write: no space left on the device" in result.output
    assert "stopped: no space left for the results" in result.output and "2 cases not run" in result.output
    names = sorted(p.name for p in out.iterdir())
    assert names == [".fowtsim-sweep.lock", "k_1 m.nc", "k_1 m_statistics.csv", "k_2 m_failed.json",
                     "sweep_settings.csv", "sweep_summary.csv"]  # no half-written file, nothing of the cases not run
    with open(out / "sweep_summary.csv") as fh:
        status = [r["status"] for r in csv.DictReader(fh)]
    assert status[0] == "ok" and status[1].startswith("failed: NoSpaceError") and status[2:] == ["not run"] * 2

    subprocess.run(["mount", "-o", "remount,size=16m", str(small_disk)], check=True)
    again = CliRunner().invoke(main, ["sweep", str(path), "--serial", "--out", str(out)])
    assert again.exit_code == 0, again.output
    assert "3 ran, 1 already done, 0 failed" in again.output
    with open(out / "sweep_summary.csv") as fh:
        assert [r["status"] for r in csv.DictReader(fh)] == ["ok"] * 4
    assert not list(out.glob("*_failed.json")) and not list(out.glob(".k_*"))


def test_a_sweep_killed_mid_case_loses_nothing_and_resumes_without_duplicates(tmp_path):
    """SIGKILL while a case runs (no handler runs, no file is closed): no case looks
    finished unless it is, a half-written temporary is never taken for a result, the lock
    goes with the process, and the resumed sweep runs only what is missing, once."""
    import csv
    import signal
    import subprocess
    import sys

    sweep = {"kind": "sweep", "name": "k", "base": {**PLATFORM, "duration": "600 s", "dt": "0.05 s"},
             "rows": [{"waves.height": h} for h in ("1 m", "2 m", "3 m")]}
    path = tmp_path / "sweep.yaml"
    path.write_text(yaml.safe_dump(sweep))
    out = tmp_path / "out"
    cmd = [sys.executable, "-m", "fowtsim.cli", "sweep", str(path), "--serial", "--out", str(out)]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    deadline = time.time() + 120
    while time.time() < deadline and not list(out.glob("*_statistics.csv")):
        time.sleep(0.05)  # the first case finished: the second is running now
    time.sleep(0.3)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    assert list(out.glob("*_statistics.csv")), "the first case should have finished before the kill"
    # a write cut by the kill leaves at most a hidden temporary, never a result's name
    (out / ".k_3 m.nc.tmpcut").write_bytes(b"\x89HDF half")
    for name in (c.name for c in expand_sweep(Sweep(**sweep))):
        assert (out / f"{name}.nc").is_file() == (out / f"{name}_statistics.csv").is_file(), name
    before = {p.name: p.stat().st_mtime_ns for p in out.glob("*.nc")}
    resumed = CliRunner().invoke(main, ["sweep", str(path), "--serial", "--out", str(out)])
    assert resumed.exit_code == 0, resumed.output
    ran = int(resumed.output.split(" ran,")[0].split()[-1])
    assert ran == 3 - len(before) and f"{len(before)} already done" in resumed.output
    assert {p.name: p.stat().st_mtime_ns for p in out.glob("*.nc") if p.name in before} == before
    with open(out / "sweep_summary.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert sorted(r["case"] for r in rows) == sorted(c.name for c in expand_sweep(Sweep(**sweep)))
    assert all(r["status"] == "ok" for r in rows)


def test_a_bottom_fixed_fault_keeps_the_series_up_to_it_marked_failed(tmp_path):
    """A user's controller that brakes the rotor with ten times the rated torque stalls it:
    the run stops with the rotor named, and keeps what it computed up to the stall as
    NAME_failed.nc (as the floating turbine does), nothing that looks finished."""
    import xarray as xr

    data = {"kind": "fixed-turbine", "name": "brake", "duration": "60 s", "dt": "0.05 s",
            "rotor": {"n_radial": 10, "n_azimuth": 8}, "wind": {"kind": "steady", "mean": "12 m/s"},
            "control": {"strategy": "python", "python": "tests.control.test_interface:Recorder",
                        "parameters": {"pitch_deg": 0.0, "torque": 2.0e8}}, "output": {"plots": False}}
    result = CliRunner().invoke(main, ["run", str(_write(tmp_path, data)), "--out", str(tmp_path / "out")])
    assert result.exit_code != 0
    found = re.search(r"rotor speed out of range \(stalled or run away\) or non-finite rotor loads at t = ([\d.]+) s",
                      " ".join(result.output.split()))
    assert found, result.output
    stall = float(found.group(1))
    assert 0.0 < stall < 60.0
    with xr.open_dataset(tmp_path / "out" / "brake_failed.nc") as ds:
        assert ds.attrs["status"].startswith("failed: ") and ds.attrs["case"] == "brake"
        assert float(ds.time[-1]) == pytest.approx(stall, abs=1e-9)
        speed = ds.RotSpeed.values
        assert speed[0] > 7.0 and np.all(np.diff(speed[1:-1]) < 0)  # braked all the way down
    assert _no_results(tmp_path / "out")


def test_a_sweep_records_every_setting_of_every_case(tmp_path):
    """Varied and fixed settings alike, as the case that ran (SI, defaults filled in), so a
    summary row is traced to exactly what produced it."""
    import csv
    import json

    import xarray as xr

    sweep = {"kind": "sweep", "name": "s", "base": {**PLATFORM, "duration": "0.5 min"},
             "rows": [{"waves.height": h} for h in ("1 m", "3 m")]}
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["sweep", str(_write(tmp_path, sweep, "sweep.yaml")), "--serial", "--out",
                                       str(out)])
    assert result.exit_code == 0, result.output
    with open(out / "sweep_settings.csv") as fh:
        rows = list(csv.DictReader(fh))
    assert [r["case"] for r in rows] == ["s_1 m", "s_3 m"]
    assert [float(r["waves.height"]) for r in rows] == [1.0, 3.0]          # varied
    assert {float(r["duration"]) for r in rows} == {30.0}                    # fixed, in SI
    assert {r["mooring.model"] for r in rows} == {"quasi-static"}           # a default filled in
    with xr.open_dataset(out / "s_3 m.nc") as ds:
        ran = json.loads(ds.attrs["case_json"])
    assert float(rows[1]["waves.period"]) == ran["waves"]["period"] and float(rows[1]["dt"]) == ran["dt"]


def test_more_threads_than_numbas_pool_is_named_before_anything_runs(tmp_path):
    import numba

    pool = int(numba.config.NUMBA_NUM_THREADS)
    out = tmp_path / "out"
    result = CliRunner().invoke(main, ["run", str(_write(tmp_path, PLATFORM)), "--threads", str(pool + 1),
                                       "--out", str(out)])
    assert result.exit_code == 2, result.output
    assert f"threads must be 1..{pool} (numba's pool, NUMBA_NUM_THREADS={pool}), got {pool + 1}" in result.output
    assert "Traceback" not in result.output and _no_results(out)
