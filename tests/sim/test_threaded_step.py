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
from fowtsim.errors import ModelError
from tests.sim.small_cases import DT, small_turbulent_case

# the dynamic inflow reads the stations after they are solved, as the quasi-steady rotor does:
# one of them keeps the test short (each is a compilation of the threaded loop)
INFLOWS = ("quasi-steady",)
needs_two = pytest.mark.skipif(int(numba.config.NUMBA_NUM_THREADS) < 2, reason="numba's pool has one thread")


@needs_two
def test_two_threads_give_the_one_thread_channels_bit_for_bit(iea15, monkeypatch):
    import time

    import fowtsim.sim.floating as floating
    from fowtsim.aero.dynamic_inflow import DynamicInflow
    from fowtsim.control.strategies import PaperController, strategy
    from fowtsim.sim.floating import FloatingTurbine

    model, field, cs, schedule, disk, op = small_turbulent_case(iea15, 40.0)
    helper = floating.team_helper

    def late_helper(h, team, platform, state, rotor, work):  # joins some 50 steps into each chunk
        head, seen, give_up = state.counters[1], 0, time.perf_counter() + 2.0
        while seen < 50 and time.perf_counter() < give_up:
            if state.counters[1] != head:  # the radiation memory's ring advances every step
                head, seen = state.counters[1], seen + 1
        return helper(h, team, platform, state, rotor, work)

    # (pool, disk threads, parallel region, the team's helper): one thread; two in a
    # region a step; a two-thread disk on a pool of one, where numba runs the packets one
    # after the other, so the first finds the second's block of stations not yet sampled
    # and samples those stations itself; the team of the whole loop; a team whose helper
    # never joins a step (the lead must not wait for it) and one whose helper starts late
    configs = {"one": (1, 1, "loop", helper), "step": (2, 2, "step", helper), "step, pool of one": (1, 2, "step", helper),
               "team": (2, 2, "loop", helper), "team, no helper": (2, 2, "loop", lambda *args: None),
               "team, late helper": (2, 2, "loop", late_helper)}
    runs, shares, helper_steps = {}, {}, {}
    for inflow in INFLOWS:
        for name, (pool, threads, region, team_helper) in configs.items():
            set_threads(pool)
            monkeypatch.setattr(floating, "team_helper", team_helper)
            try:
                d = disk.with_inflow(DynamicInflow(inflow)).with_threads(threads)
                sim = FloatingTurbine(iea15, model, d, field, PaperController(iea15, cs, strategy("modified"), DT),
                                      "rotor_average", thrust_ramp=10.0, parallel_region=region)
                q0 = sim.steady_pose(op.rotor_speed, op.pitch, op.generator_torque, iterations=0)
                ds = sim.run(op.rotor_speed, op.pitch, op.generator_torque, q0=q0,
                             chunk=-(-model.n_steps // 2))  # two chunks, each with its helpers
            finally:
                set_threads(1)
            runs[inflow, name] = ds
            shares[inflow, name] = sim.last_share_out
            helper_steps[inflow, name] = sim.last_helper_steps
    for inflow in INFLOWS:
        one = runs[inflow, "one"]
        for name in configs:
            two = runs[inflow, name]
            assert set(one.data_vars) == set(two.data_vars)
            for channel in one.data_vars:
                np.testing.assert_array_equal(one[channel].values, two[channel].values, err_msg=f"{name} {channel}")
        assert float(one.PtfmPitch.std()) > 0.05  # the platform moved: the held loads mattered
        for name in ("step", "team", "team, late helper"):
            from_hub, from_tip = shares[inflow, name]
            assert from_hub + from_tip == 12 and from_hub >= 0 and from_tip >= 0
        for name in ("team", "team, late helper"):
            # the helper solved stations (in the last step too, unless the host held its thread
            # back then: a busy host did, 2026-12-25)
            assert helper_steps[inflow, name] > 0
        assert helper_steps[inflow, "team, no helper"] == 0
        assert shares[inflow, "step, pool of one"] == (12, 0)  # one thread in turn: the first packet took them all
        assert shares[inflow, "team, no helper"] == (12, 0)  # the lead alone took them all
        assert shares[inflow, "one"] is None
    with pytest.raises(ModelError, match="parallel_region must be one of"):
        FloatingTurbine(iea15, model, disk, field, PaperController(iea15, cs, strategy("modified"), DT),
                        parallel_region="sectors")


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
