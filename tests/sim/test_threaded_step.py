"""The threaded floating-turbine step (issue 15): the rotor's stations and the platform's
held loads (radiation memory, wave excitation) share numba's threads, and the result is
the one-thread run's bit for bit, whatever the share-out. Kind: regression against the
one-thread path (the physics is checked elsewhere) and behaviour of the share-out."""

from __future__ import annotations

import platform as host

import numba
import numpy as np
import pytest

from fowtsim.sim.floating import rebalance

# the dynamic inflow reads the stations after they are solved, as the quasi-steady rotor does:
# one of them keeps the test short (each is a compilation of the threaded loop)
INFLOWS = ("quasi-steady",)
needs_two = pytest.mark.skipif(int(numba.config.NUMBA_NUM_THREADS) < 2, reason="numba's pool has one thread")


@needs_two
def test_two_threads_give_the_one_thread_channels_bit_for_bit(iea15):
    from fowtsim._numerics import set_threads
    from fowtsim.aero.dynamic_inflow import DynamicInflow
    from fowtsim.cases.control_study import control_schedule
    from fowtsim.control.strategies import PaperController, strategy
    from fowtsim.io.platforms import load_platform
    from fowtsim.sim.floating import FloatingTurbine
    from fowtsim.sim.platform import PlatformModel
    from fowtsim.waves.realisation import WaveRealisation
    from fowtsim.wind.turbulence import TurbulenceSpec, generate_turbulence

    duration, dt = 40.0, 13.1 / 200
    platform = load_platform("VolturnUS-S")
    cs, schedule, disk = control_schedule(iea15, n_radial=12, n_azimuth=8)
    field = generate_turbulence(TurbulenceSpec(mean_speed=12.0, duration=duration + dt, dt=dt, turbulence_class="B",
                                               seed=3, n_y=9, n_z=9))
    waves = WaveRealisation.irregular_jonswap(8.5, 13.1, gamma=2.75, duration=duration + dt, dt=dt, seed=3,
                                              depth=platform.water_depth)
    model = PlatformModel.build(platform, waves, dt=dt, duration=duration, wave_ramp=10.0)
    op = schedule.operating_point(12.0)
    runs, shares = {}, {}
    for inflow in INFLOWS:
        for threads in (1, 2):
            set_threads(threads)
            try:
                d = disk.with_inflow(DynamicInflow(inflow)).with_threads(threads)
                sim = FloatingTurbine(iea15, model, d, field, PaperController(iea15, cs, strategy("modified"), dt),
                                      "rotor_average", thrust_ramp=10.0)
                q0 = sim.steady_pose(op.rotor_speed, op.pitch, op.generator_torque, iterations=0)
                ds = sim.run(op.rotor_speed, op.pitch, op.generator_torque, q0=q0)
            finally:
                set_threads(1)
            runs[inflow, threads] = ds
            shares[inflow, threads] = sim.last_share_out
    for inflow in INFLOWS:
        one, two = runs[inflow, 1], runs[inflow, 2]
        assert set(one.data_vars) == set(two.data_vars)
        for name in one.data_vars:
            np.testing.assert_array_equal(one[name].values, two[name].values, err_msg=f"{inflow} {name}")
        assert float(one.PtfmPitch.std()) > 0.05  # the platform moved: the held loads mattered
        first, *cycles = shares[inflow, 2]
        assert 0 <= first <= 12
        if host.machine() in ("x86_64", "AMD64"):
            assert min(cycles) > 0  # each thread's share was timed
        assert shares[inflow, 1] is None


def test_the_share_out_moves_one_station_towards_the_faster_thread():
    cases = [([20, 1000, 500], 19),   # the first share (with the held loads) took longer: one station off it
             ([20, 100, 500], 21),    # it was quicker: one more
             ([20, 505, 500], 20),    # within half a station's time (500 / 30): left as it is
             ([0, 1000, 500], 0),     # never below none
             ([50, 10, 500], 50)]     # nor above all
    for balance, first in cases:
        b = np.array(balance, np.int64)
        rebalance(b, 50, 2)
        assert b[0] == first, (balance, b[0])
    b = np.array([7, 100], np.int64)
    rebalance(b, 50, 1)  # one thread: nothing to share
    assert b[0] == 7
