"""The atomics the threaded loop's team waits and joins with (``fowtsim._numerics``):
a compare-and-exchange moves a slot only from the value expected, and a waiting loop
reads its clock only every 256th pass. Kind: behaviour."""

from __future__ import annotations

import platform

import numpy as np
import pytest

from fowtsim._numerics import atomic_load, atomic_store, compare_exchange, njit, wait_pass


def test_compare_exchange_moves_a_slot_only_from_the_expected_value():
    @njit(cache=False)
    def _exchanges(slots):
        atomic_store(slots, 1, 5)  # a step open: 4 k + 1, k = 1
        joined = compare_exchange(slots, 1, 5, 6)  # a helper joins
        closed = compare_exchange(slots, 1, 5, 7)  # the lead's close then fails, and sees the join
        return joined, closed, atomic_load(slots, 1), slots[0], slots[2]

    slots = np.zeros(3, np.int64)
    assert _exchanges(slots) == (5, 6, 6, 0, 0)


def test_a_wait_reads_its_clock_every_256th_pass_and_keeps_its_start():
    if platform.machine() not in ("x86_64", "AMD64"):
        pytest.skip("LLVM's readcyclecounter reads 0 where the target has no counter")

    @njit(cache=False)
    def _wait(n, since):
        out = np.zeros(n, np.int64)
        for k in range(n):
            since = wait_pass(k, since)
            out[k] = since
        return out

    started = _wait(600, 0)
    assert (started[:255] == 0).all() and started[255] > 0  # the start taken at the 256th pass
    assert (started[255:] == started[255]).all()  # and kept
    assert (_wait(600, 1) == 1).all()  # a wait begun long ago (it yields) keeps its start too
