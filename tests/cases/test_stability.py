"""The stability map from coupled free decays: the paper's negative damping (Section
4.2.1) and its cure, and the classic instability of a conventional pitch controller tuned
above the platform-pitch frequency (Section 4.2.4). Kind: paper behaviour."""

from __future__ import annotations

import csv

import numpy as np

from click.testing import CliRunner

from fowtsim.cases.stability import stability_cases, stability_map
from fowtsim.cli import main


def test_stability_map_shows_negative_damping_and_its_cure(tmp_path):
    out = tmp_path / "map"
    result = CliRunner().invoke(main, ["stability", "--winds", "14", "--rotor", "20", "12", "--duration", "300",
                                       "--serial", "--out", str(out)])
    assert result.exit_code == 0, result.output
    with open(out / "stability_map.csv") as fh:
        zeta = {r["strategy"]: float(r["damping_ratio"]) for r in csv.DictReader(fh)}
    assert zeta["baseline"] < -0.01                 # the oscillation grows
    assert zeta["const_kbeta"] > 0.05               # constant k_beta adds damping
    assert 0.0 < zeta["modified"] < zeta["const_kbeta"]  # Eq. (29): C_aero ~ 0, hydrodynamic damping left
    assert (out / "stability_map.png").is_file()


def test_conventional_pitch_control_tuned_above_the_platform_frequency_is_unstable(tmp_path):
    cases = stability_cases(["conventional"], [16.0], parameter="pitch_omega", values=[0.05, 0.3],
                            duration=300.0, rotor=(20, 12))
    table = stability_map(cases, tmp_path, serial=True, parameter="pitch_omega", plots=False)["table"]
    zeta = dict(zip(table["value"], table["damping_ratio"]))
    assert zeta[0.05] > 0.05 and zeta[0.3] < 0.0  # omega_des 0.3 rad/s > 0.22 rad/s (pitch)


def test_a_map_with_roll_held_keeps_roll_at_zero_and_the_modified_pitch_damped(tmp_path):
    """``--dofs`` holds the DOFs left out (ElastoDyn's DOF switches): with roll held, the
    modified strategy's pitch decay at 24 m/s is damped (the paper: the negative damping
    eliminated), the held roll exactly zero."""
    out = tmp_path / "map"
    result = CliRunner().invoke(main, ["stability", "--strategies", "modified", "--winds", "24", "--rotor", "20", "12",
                                       "--duration", "300", "--dofs", "surge,sway,heave,pitch,yaw", "--serial",
                                       "--out", str(out)])
    assert result.exit_code == 0, result.output
    with open(out / "stability_map.csv") as fh:
        (row,) = list(csv.DictReader(fh))
    assert float(row["damping_ratio"]) > 0.005
    import xarray as xr

    with xr.open_dataset(next(out.glob("*.nc"))) as ds:
        assert np.all(ds.PtfmRoll.values == 0.0) and np.all(ds.PtfmRVxi.values == 0.0)
    bad = CliRunner().invoke(main, ["stability", "--winds", "24", "--dofs", "surge,rol", "--serial",
                                    "--out", str(tmp_path / "bad")])
    assert bad.exit_code != 0 and "dofs" in bad.output and "rol" in bad.output


def test_a_parameter_held_in_every_decay_reaches_each_case():
    """``--set NAME=VALUE`` (``fixed``): one parameter held while another is mapped; a bad
    item names the option."""
    cases = stability_cases(["modified"], [20.0], parameter="hub_velocity_washout", values=[0.0, 0.1],
                            fixed={"pitch_kp_min": 0.0})
    assert [c.case.control.parameters for c in cases] == [{"pitch_kp_min": 0.0, "hub_velocity_washout": 0.0},
                                                           {"pitch_kp_min": 0.0, "hub_velocity_washout": 0.1}]
    bad = CliRunner().invoke(main, ["stability", "--winds", "20", "--set", "pitch_kp_min", "--serial"])
    assert bad.exit_code != 0 and "--set" in bad.output and "NAME=VALUE" in bad.output
