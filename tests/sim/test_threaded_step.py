"""The threaded floating-turbine step (issue 15): the rotor's stations and the platform's
loads at the prediction (radiation memory, wave excitation, the drag strips and the
mooring lines) share numba's threads, and the result is the one-thread run's bit for bit,
whatever thread takes which station. Kind: regression against the one-thread path (the
physics is checked elsewhere) and behaviour of the claiming of stations."""

from __future__ import annotations

import numba
import numpy as np
import pytest

from fowtsim._numerics import fetch_add, njit, prange, set_threads

# the dynamic inflow reads the stations after they are solved, as the quasi-steady rotor does:
# one of them keeps the test short (each is a compilation of the threaded loop)
INFLOWS = ("quasi-steady",)
needs_two = pytest.mark.skipif(int(numba.config.NUMBA_NUM_THREADS) < 2, reason="numba's pool has one thread")


@needs_two
def test_two_threads_give_the_one_thread_channels_bit_for_bit(iea15):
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
        # (pool, disk): one thread; two; a two-thread disk on a pool of one, where numba runs
        # the packets one after the other, so the first finds the second's block of stations
        # not yet sampled and samples those stations itself
        for pool, threads in ((1, 1), (2, 2), (1, 2)):
            set_threads(pool)
            try:
                d = disk.with_inflow(DynamicInflow(inflow)).with_threads(threads)
                sim = FloatingTurbine(iea15, model, d, field, PaperController(iea15, cs, strategy("modified"), dt),
                                      "rotor_average", thrust_ramp=10.0)
                q0 = sim.steady_pose(op.rotor_speed, op.pitch, op.generator_torque, iterations=0)
                ds = sim.run(op.rotor_speed, op.pitch, op.generator_torque, q0=q0)
            finally:
                set_threads(1)
            runs[inflow, pool, threads] = ds
            shares[inflow, pool, threads] = sim.last_share_out
    for inflow in INFLOWS:
        one = runs[inflow, 1, 1]
        for key in ((inflow, 2, 2), (inflow, 1, 2)):
            two = runs[key]
            assert set(one.data_vars) == set(two.data_vars)
            for name in one.data_vars:
                np.testing.assert_array_equal(one[name].values, two[name].values, err_msg=f"{key} {name}")
        assert float(one.PtfmPitch.std()) > 0.05  # the platform moved: the held loads mattered
        from_hub, from_tip = shares[inflow, 2, 2]
        assert from_hub + from_tip == 12 and from_hub >= 0 and from_tip >= 0
        assert shares[inflow, 1, 2] == (12, 0)  # one thread in turn: the first packet took them all
        assert shares[inflow, 1, 1] is None


@njit(parallel=True)
def _claim_all(n, packets, counters, owner):
    # the claiming of stations_beside_held_loads, with work in place of a station
    for packet in prange(packets):
        while fetch_add(counters, 0, 1) < n:
            k = fetch_add(counters, 1, 1)
            acc = 0.0
            for j in range(500):
                acc += np.sqrt(j + k)
            owner[k] = packet if acc > 0.0 else -2


@needs_two
def test_threads_claim_each_station_once():
    set_threads(2)
    try:
        for _ in range(3):
            counters = np.zeros(2, np.int64)
            owner = np.full(20000, -1)
            _claim_all(owner.size, 2, counters, owner)
            assert (owner >= 0).all()  # every one claimed, and none twice (each claim a new k)
            assert counters[1] == owner.size and counters[0] == owner.size + 2  # one last claim each: refused
    finally:
        set_threads(1)
