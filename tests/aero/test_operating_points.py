"""Steady schedule of the bottom-fixed IEA 15 MW (paper Section 4.1.1, Fig. 7) and the
sensitivities of Eqs. (10), (11), (24). Kind: regression against the paper's values."""

from __future__ import annotations

import numpy as np
import pytest

from fowtsim.aero.operating_points import OperatingSchedule
from fowtsim.aero.rotor import RotorDisk
from fowtsim.aero.steady import SteadyRotor

RPM = np.pi / 30


@pytest.fixture(scope="module")
def schedule(iea15):
    return OperatingSchedule(iea15, SteadyRotor(RotorDisk.from_rotor(iea15.rotor, 50, 36)))


@pytest.fixture(scope="module")
def points(schedule):
    return {p.wind_speed: p for p in schedule.table(np.array([4.0, 6.0, 8.0, 10.0, 12.0, 16.0, 20.0, 25.0]))}


def test_rated_wind_speed_near_paper(schedule):
    # paper: 10.59 m/s. Rated wind scales as Cp^-1/2; see the issue note for the gap.
    assert abs(schedule.rated_wind_speed - 10.59) / 10.59 < 0.025


def test_regions(points):
    # DISCON.IN gives the speeds in rad/s to 5 digits (0.5236, 0.79168)
    assert points[4.0].region == "1.5" and abs(points[4.0].rotor_speed / RPM - 5.0) < 1e-3
    assert points[4.0].pitch > 0.0  # minimum-pitch schedule raises Cp at high TSR
    assert points[8.0].region == "2" and abs(points[8.0].tsr - 9.0) < 1e-9
    assert points[8.0].pitch == 0.0
    for v in (12.0, 16.0, 20.0, 25.0):
        p = points[v]
        assert p.region == "3"
        assert abs(p.rotor_speed / RPM - 7.56) < 1e-3
        assert abs(p.electrical_power - 15e6) / 15e6 < 1e-3
        assert abs(p.generator_torque - 19.7868e6) / 19.7868e6 < 1e-3
        # the generator holds rated torque; the aerodynamic torque matches it to the pitch
        # root's tolerance, on either side (a run started from the point stays in limits)
        assert p.generator_torque <= p.aero_torque and p.generator_torque <= 19786800.0
        assert abs(p.aero_torque / 19786800.0 - 1.0) < 1e-7


def test_pitch_rises_with_wind_above_rated(points):
    pitches = [points[v].pitch for v in (12.0, 16.0, 20.0, 25.0)]
    assert np.all(np.diff(pitches) > 0)
    assert np.rad2deg(pitches[-1]) < 25.0


def test_sensitivity_signs(points):
    for v in (12.0, 16.0, 20.0):
        p = points[v]
        assert p.dtau_dbeta < 0 and p.dthrust_dbeta < 0 and p.dtau_domega < 0
        # paper Eq. (28): dF/dV along the baseline schedule is negative above rated
        assert p.dthrust_dv_closed_loop < 0
        # region 3 holds rated torque, so the closed-loop torque sensitivity vanishes
        assert abs(p.dtau_dv_closed_loop) < 1e-6 * abs(p.dtau_dv)
    assert points[8.0].dthrust_dv_closed_loop > 0


def test_closed_loop_sensitivity_matches_schedule_difference(schedule, points):
    """d(thrust)/dV along the schedule equals a finite difference of the schedule itself."""
    for v in (8.0, 16.0):
        h = 0.05
        thrust = []
        for vv in (v - h, v + h):
            _, omega, pitch = schedule.setpoint(vv)
            thrust.append(schedule.steady.loads(vv, omega, pitch).thrust)
        fd = (thrust[1] - thrust[0]) / (2 * h)
        assert abs(fd / points[v].dthrust_dv_closed_loop - 1) < 0.02
