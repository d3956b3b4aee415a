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
