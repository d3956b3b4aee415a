"""The step API (fowtsim.Simulation): stepping a case to its end gives what
fowtsim.simulate gives for it, a command replaces the controller's for one step, and the
clock and the bad inputs behave. Kind: regression of the interface."""

from __future__ import annotations

import numpy as np
import pytest

import fowtsim
from fowtsim.cases.schema import parse_case
from fowtsim.errors import InputError

CASE = {"kind": "floating-turbine", "name": "api", "mass": "paper-table1", "duration": 30.0, "dt": 0.1,
        "rotor": {"n_radial": 20, "n_azimuth": 12}, "waves": {"kind": "regular", "height": 3.0, "period": 10.0},
        "wind": {"kind": "steady", "mean": 14.0}, "control": {"strategy": "modified"},
        "output": {"plots": False}}


def test_stepping_to_the_end_is_the_compiled_run():
    case = parse_case(CASE, "case.yaml")
    reference = fowtsim.simulate(case).dataset
    with fowtsim.Simulation(case) as sim:
        sim.run_until(sim.duration)
        assert sim.finished and sim.time == pytest.approx(30.0)
        stepped = sim.results()
    for name in ("PtfmPitch", "PtfmSurge", "RotSpeed", "BldPitch1", "GenTq", "RtFldFxh", "FairTen1", "WindOp"):
        assert np.array_equal(stepped[name].values, reference[name].values, equal_nan=True), name


def test_a_command_replaces_the_controller_for_one_step():
    with fowtsim.Simulation(parse_case(CASE, "case.yaml")) as sim:
        sim.run_until(10.0)
        assert sim.time == pytest.approx(10.0)
        before = sim.channels["BldPitch1"]
        sim.command(pitch=np.deg2rad(15.0))
        sim.step()
        assert sim.channels["BldPitch1"] == pytest.approx(15.0)
        assert sim.state.shape == (13,) and sim.state[12] == pytest.approx(sim.channels["RotSpeed"] * np.pi / 30)
        sim.step(5)  # the controller takes over again, from the measured 15 deg within its rate limit
        assert abs(sim.channels["BldPitch1"] - 15.0) <= 5 * 0.1 * 2.0 + 1e-9
        assert abs(before - 15.0) > 2.0
        with pytest.raises(InputError, match="finite"):
            sim.command(torque=float("nan"))


def test_the_step_api_runs_floating_cases_only():
    with pytest.raises(InputError, match="floating-turbine"):
        fowtsim.Simulation(parse_case({"kind": "platform", "duration": 10.0}, "case.yaml"))
