"""The compiled kernels' disk cache is keyed by the package's sources, so an edit of one
kernel cannot leave a stale copy inside another (numba checks a cached function against
its own file only). Kind: regression."""

from __future__ import annotations

import os
import subprocess
import sys

from fowtsim._numerics.jit import source_hash


def test_source_hash_changes_with_any_source_file(tmp_path):
    (tmp_path / "a.py").write_text("x = 1\n")
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "b.py").write_text("y = 2\n")
    first = source_hash(tmp_path)
    assert source_hash(tmp_path) == first
    (tmp_path / "sub" / "b.py").write_text("y = 3\n")
    assert source_hash(tmp_path) != first


def test_kernels_cache_under_the_source_hash(tmp_path):
    env = {k: v for k, v in os.environ.items() if k != "NUMBA_CACHE_DIR"}
    env["FOWTSIM_CACHE_DIR"] = str(tmp_path)
    code = ("import numba, fowtsim._numerics.jit as j; "
            "print(numba.config.CACHE_DIR); print(j.source_hash())")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
    cache_dir, digest = out.stdout.split()
    assert cache_dir == str(tmp_path / "numba" / digest)


def test_the_collector_is_paused_while_numba_compiles_and_resumed_after():
    """The cyclic collector is off inside a compilation (seen from a kernel's typing, which
    runs in it) and on again after it, also after a compilation that fails; nothing changes
    for a process that had switched it off itself."""
    code = """
import gc
import numba
from numba.extending import overload
import fowtsim._numerics.jit  # installs the listener

seen = []
def probe():
    pass
@overload(probe)
def _probe():
    seen.append(gc.isenabled())
    return lambda: 1
@numba.njit
def uses_probe():
    return probe()
@numba.njit
def fails(x):
    return x.no_such_attribute
assert gc.isenabled()
assert uses_probe() == 1 and seen == [False], seen
assert gc.isenabled()
try:
    fails(1.0)
except numba.core.errors.TypingError:
    pass
else:
    raise AssertionError("the kernel compiled")
assert gc.isenabled()
gc.disable()
@numba.njit
def other():
    return 2
assert other() == 2 and not gc.isenabled()
print("ok")
"""
    env = dict(os.environ, FOWTSIM_PAUSE_GC_WHILE_COMPILING="on")
    out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert out.returncode == 0 and out.stdout.strip() == "ok", out.stderr
    env["FOWTSIM_PAUSE_GC_WHILE_COMPILING"] = "off"
    off = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True)
    assert off.returncode != 0 and "[True]" in off.stderr  # the switch restores the collector's passes
