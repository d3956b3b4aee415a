"""TurbSim .bts files: round trip, a small hand-built file, a truncated file. Kind: analytical."""

from __future__ import annotations

import struct

import numpy as np
import pytest

from fowtsim.io.errors import InputFileError
from fowtsim.io.turbsim import TurbSimGrid, read_bts, write_bts


def test_round_trip_with_tower(tmp_path):
    rng = np.random.default_rng(11)
    nt, nz, ny, ntw = 7, 4, 5, 2
    u = rng.normal([12.0, 0.0, 0.0], [1.5, 1.0, 0.7], (nt, nz, ny, 3)).astype(np.float32)
    tower = rng.normal([9.0, 0.0, 0.0], 1.0, (nt, ntw, 3)).astype(np.float32)
    grid = TurbSimGrid(y=np.linspace(-20, 20, ny), z=np.linspace(130, 170, nz), dt=0.05, u=u,
                       hub_height=150.0, hub_speed=12.0, tower=tower,
                       z_tower=130.0 - 40.0 / 3.0 * np.arange(ntw), periodic=True, description="test")
    back = read_bts(write_bts(grid, tmp_path / "f.bts"))
    for k in range(3):
        span = max(u[..., k].max(), tower[..., k].max()) - min(u[..., k].min(), tower[..., k].min())
        tol = span / 65534 * 0.51
        assert np.max(np.abs(back.u[..., k] - u[..., k])) <= tol
        assert np.max(np.abs(back.tower[..., k] - tower[..., k])) <= tol
    np.testing.assert_allclose(back.y, grid.y)
    np.testing.assert_allclose(back.z, grid.z, rtol=1e-6)
    np.testing.assert_allclose(back.z_tower, grid.z_tower, rtol=1e-6)
    assert back.periodic and back.description == "test"
    assert back.dt == pytest.approx(0.05) and back.hub_height == pytest.approx(150.0)


def test_writer_rejects_tower_off_the_grid_spacing(tmp_path):
    grid = TurbSimGrid(y=np.linspace(-20, 20, 3), z=np.linspace(130, 170, 3), dt=0.1,
                       u=np.ones((2, 3, 3, 3), np.float32), hub_height=150.0, hub_speed=1.0,
                       tower=np.ones((2, 2, 3), np.float32), z_tower=np.array([130.0, 125.0]),
                       periodic=False)
    with pytest.raises(ValueError, match="tower points must run down from the grid bottom"):
        write_bts(grid, tmp_path / "x.bts")


def _hand_built(n_steps_written: int) -> bytes:
    nz, ny, ntw, nt = 2, 3, 1, 2
    head = struct.pack("<h4l", 7, nz, ny, ntw, nt)
    head += struct.pack("<6f", 10.0, 5.0, 0.5, 8.0, 100.0, 95.0)
    head += struct.pack("<6f", 100.0, -800.0, 100.0, 0.0, 100.0, 0.0)  # u = (i + 800)/100
    head += struct.pack("<l", 2) + b"hi"
    body = b""
    for it in range(n_steps_written):
        for iz in range(nz):
            for iy in range(ny):
                body += struct.pack("<3h", 100 * it + 10 * iz + iy, iy, -iz)
        body += struct.pack("<3h", -100, 0, 0)  # tower point
    return head + body


def test_hand_built_file(tmp_path):
    p = tmp_path / "small.bts"
    p.write_bytes(_hand_built(2))
    g = read_bts(p)
    assert g.u.shape == (2, 2, 3, 3) and g.tower.shape == (2, 1, 3)
    np.testing.assert_allclose(g.y, [-5.0, 0.0, 5.0])
    np.testing.assert_allclose(g.z, [95.0, 105.0])
    # u = (stored + 800) / 100 at it=1, iz=1, iy=2: stored 112
    assert g.u[1, 1, 2, 0] == pytest.approx(9.12, abs=1e-5)
    assert g.u[1, 1, 2, 1] == pytest.approx(0.02) and g.u[1, 1, 2, 2] == pytest.approx(-0.01)
    assert g.tower[0, 0, 0] == pytest.approx(7.0) and g.z_tower[0] == pytest.approx(95.0)
    assert g.description == "hi" and not g.periodic


def test_truncated_file(tmp_path):
    p = tmp_path / "cut.bts"
    p.write_bytes(_hand_built(1))
    with pytest.raises(InputFileError, match="cut.bts: truncated"):
        read_bts(p)
    p.write_bytes(b"\x07\x00")
    with pytest.raises(InputFileError, match="truncated"):
        read_bts(p)
