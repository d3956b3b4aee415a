"""A kernel is compiled once for one set of argument types: a constant passed to a compiled
function (``True``, ``0``, a row number) or a prange's unsigned index made numba compile it
again for that constant or that integer type (2026-12-25: the BEMT's station solve four
times over, the rotor step seven; a quarter of the test suite's compile time). Kind:
regression of the compile time, which the benchmarks do not see (they run warm)."""

from __future__ import annotations

import gc
from collections import Counter

import numba
import numpy as np
from numba.core import types
from numba.core.registry import CPUDispatcher

from fowtsim._numerics import njit, set_threads, unliteral


def _general(t):
    t = types.unliteral(t)
    return "integer" if isinstance(t, types.Integer) else str(t)


def _compiled_twice() -> list[str]:
    """fowtsim's kernels with two compiled versions whose argument types differ only in
    constants or integer width or sign."""
    twice = []
    for obj in gc.get_objects():
        try:
            if not isinstance(obj, CPUDispatcher) or len(obj.signatures) < 2:
                continue
        except ReferenceError:  # a weak proxy whose object is gone
            continue
        name = f"{obj.py_func.__module__}.{obj.py_func.__qualname__}"
        if not name.startswith("fowtsim."):
            continue
        versions = Counter(tuple(_general(a) for a in sig) for sig in obj.signatures)
        if any(n > 1 for n in versions.values()):
            twice.append(f"{name}: {[str(s) for s in obj.signatures]}")
    return twice


def test_unliteral_passes_the_value_as_a_variable():
    @njit(cache=False)
    def callee(flag, k):
        return k + 1 if flag else k - 1

    @njit(cache=False)
    def caller():
        return callee(unliteral(True), unliteral(0)), callee(unliteral(False), unliteral(3))

    assert caller() == (1, 2)
    assert [str(s) for s in callee.signatures] == ["(bool, int64)"]


def test_the_floating_turbine_compiles_each_kernel_once(iea15):
    """The floating turbine's loop on one thread, its first step cold (the constants False
    and 0) and the rest warm (True), and on a team of two (a lead passing station block 0,
    numba's per-step region passing prange's index): one version of each kernel."""
    from fowtsim.control.strategies import PaperController, strategy
    from fowtsim.sim.floating import FloatingTurbine
    from tests.sim.small_cases import DT, small_turbulent_case

    model, field, cs, schedule, disk, op = small_turbulent_case(iea15, 4.0, wave_ramp=0.0)
    configs = [(1, 1, "loop")]
    if int(numba.config.NUMBA_NUM_THREADS) >= 2:
        configs += [(2, 2, "loop"), (2, 2, "step")]
    for pool, threads, region in configs:
        set_threads(pool)
        try:
            sim = FloatingTurbine(iea15, model, disk.with_threads(threads), field,
                                  PaperController(iea15, cs, strategy("modified"), DT), "rotor_average",
                                  parallel_region=region)
            ds = sim.run(op.rotor_speed, op.pitch, op.generator_torque)
        finally:
            set_threads(1)
        assert np.isfinite(ds.RotSpeed.values).all()
    assert _compiled_twice() == []
