"""Atomic writing of result files (behaviour): a failed write keeps the earlier file, and
a written file has an ordinary file's mode, not the temporary file's private 0600."""

from __future__ import annotations

import os
import stat

import pytest

from fowtsim.io.tables import atomic_path


def test_a_written_file_gets_the_mode_the_umask_gives(tmp_path):
    mask = os.umask(0)
    os.umask(mask)
    target = tmp_path / "result.csv"
    with atomic_path(target) as tmp:
        tmp.write_text("a,b\n")
    assert stat.S_IMODE(target.stat().st_mode) == 0o666 & ~mask
    plain = tmp_path / "plain.csv"
    plain.write_text("a,b\n")
    assert stat.S_IMODE(target.stat().st_mode) == stat.S_IMODE(plain.stat().st_mode)


def test_a_failed_write_keeps_the_earlier_file_and_leaves_no_temporary(tmp_path):
    target = tmp_path / "result.csv"
    target.write_text("earlier\n")
    with pytest.raises(RuntimeError):
        with atomic_path(target) as tmp:
            tmp.write_text("half")
            raise RuntimeError("interrupted")
    assert target.read_text() == "earlier\n"
    assert [p.name for p in tmp_path.iterdir()] == ["result.csv"]
