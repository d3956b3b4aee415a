"""The controller interface: a user's Controller gets the measurements of the coupled
state (platform pitch and rate, nacelle accelerations, hub velocity, both wind signals),
its commands act, and a command the rotor model cannot take is refused at the step it
appears. Kind: interface."""

from __future__ import annotations

import numpy as np
import pytest

import fowtsim
from fowtsim.cases.schema import parse_case
from fowtsim.control.interface import Command, Controller, Measurements
from fowtsim.errors import ModelError


class Recorder(Controller):
    """Holds a fixed pitch and torque and keeps every measurement it gets."""

    name = "recorder"

    def __init__(self, pitch_deg: float = 8.0, torque: float = 1.9e7, split_after: float = -1.0):
        self.pitch, self.torque, self.split_after = np.deg2rad(pitch_deg), torque, split_after
        self.seen: list[Measurements] = []

    def reset(self, measurements: Measurements) -> None:
        self.seen = [measurements]

    def step(self, measurements: Measurements) -> Command:
        self.seen.append(measurements)
        if 0 <= self.split_after < measurements.time:
            return Command((self.pitch, self.pitch + 0.01, self.pitch), self.torque)
        return Command.collective(self.pitch, self.torque)


CASE = {"kind": "floating-turbine", "name": "iface", "mass": "paper-table1", "duration": 20.0, "dt": 0.1,
        "rotor": {"n_radial": 10, "n_azimuth": 8}, "waves": {"kind": "regular", "height": 3.0, "period": 10.0},
        "wind": {"kind": "steady", "mean": 13.0},
        "control": {"strategy": "python", "python": "tests.control.test_interface:Recorder"}}


def test_a_user_controller_gets_the_coupled_measurements():
    with fowtsim.Simulation(parse_case(CASE, "case.yaml")) as sim:
        sim.run_until(20.0)
        controller = sim._sim.controller
        ds = sim.results()
    seen = controller.seen[1:]
    assert len(seen) == 200 and seen[-1].time == pytest.approx(20.0)
    pitch = np.array([m.platform_pitch for m in seen])
    assert np.allclose(np.rad2deg(pitch), ds.PtfmPitch.values[1:])
    assert np.allclose([m.hub_velocity for m in seen], ds.HubTVxi.values[1:])
    assert np.allclose([m.rotor_average_wind for m in seen], ds.RAwind.values[1:])
    assert all(m.wind_signal == m.rotor_average_wind for m in seen)  # RAwind by default
    rates = np.array([m.platform_pitch_rate for m in seen])
    accelerations = np.array([m.rotational_acceleration for m in seen])
    assert np.abs(accelerations).max() > 0 and np.allclose(np.gradient(rates, 0.1)[5:-5], accelerations[5:-5],
                                                           atol=0.2 * np.abs(accelerations).max())
    # the first command acts from the second step (the first one holds the initial pitch)
    assert np.allclose(ds.BldPitch1.values[2:], 8.0) and np.isnan(ds.WindOp.values).all()


def test_a_command_the_rotor_cannot_take_is_refused():
    case = parse_case({**CASE, "control": {**CASE["control"], "parameters": {"split_after": 5.0}}}, "case.yaml")
    with fowtsim.Simulation(case) as sim:
        with pytest.raises(ModelError, match="one finite collective pitch"):
            sim.run_until(20.0)
        assert sim.time == pytest.approx(5.1)
