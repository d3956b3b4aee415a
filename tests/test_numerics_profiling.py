"""The perf map names a kernel compiled in the process at its machine-code address.
Kind: behaviour."""

from __future__ import annotations

import pytest

from fowtsim._numerics import njit
from fowtsim._numerics.profiling import write_perf_map


def test_a_kernel_compiled_here_is_named(tmp_path):
    @njit(cache=False)
    def _perf_map_probe(x):
        return 2.0 * x + 1.0

    assert _perf_map_probe(1.0) == 3.0
    path = write_perf_map(tmp_path / "perf.map")
    rows = [line.split(" ", 2) for line in path.read_text().splitlines()]
    named = [row for row in rows if "_perf_map_probe" in row[2]]
    assert named, "the probe kernel is not in the map"
    start, size = int(named[0][0], 16), int(named[0][1], 16)
    compiled = _perf_map_probe.overloads[_perf_map_probe.signatures[0]]
    assert start == compiled.library.get_pointer_to_function(compiled.fndesc.llvm_func_name)
    assert 0 < size <= 0x100000
    assert all(int(a, 16) < int(b, 16) for (a, _, _), (b, _, _) in zip(rows, rows[1:]))  # in address order


def test_a_proxy_whose_kernel_is_gone_is_passed_over(tmp_path):
    """A weak proxy to a dispatcher that has been collected raises on any use, ``isinstance``
    included (CI, 2026-12-25: a test before this one had dropped its kernels)."""
    import gc
    import weakref

    @njit(cache=False)
    def _short_lived(x):
        return x + 1.0

    assert _short_lived(1.0) == 2.0
    proxy = weakref.proxy(_short_lived)
    del _short_lived
    gc.collect()
    with pytest.raises(ReferenceError):
        isinstance(proxy, int)
    assert write_perf_map(tmp_path / "perf.map").exists()


def test_the_cycle_counter_counts_a_compiled_loop():
    """``cycle_counter`` (the phase timings of docs/developer.md read it between a kernel's
    parts): later reads are larger, by more across more work (x86's time-stamp counter)."""
    import platform

    import pytest

    from fowtsim._numerics import cycle_counter

    if platform.machine() not in ("x86_64", "AMD64"):
        pytest.skip("LLVM's readcyclecounter reads 0 where the target has no counter")

    @njit(cache=False)
    def _timed(n):
        start = cycle_counter()
        acc = 0.0
        for k in range(n):
            acc += (k % 7) ** 0.5
        middle = cycle_counter()
        for k in range(10 * n):
            acc += (k % 7) ** 0.5
        return middle - start, cycle_counter() - middle, acc

    short, long, _ = _timed(100_000)
    assert 0 < short < long
