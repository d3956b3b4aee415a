"""TurbSim full-field binary files (``.bts``): read and write, with tower points.

Layout (little-endian): int16 format id (7 plain, 8 periodic); int32 nz, ny, n_tower, nt;
float32 dz, dy, dt, u_hub, z_hub, z_bottom; float32 slope and offset for u, v, w;
int32 length and the ASCII description; then for each time step the int16 grid values
ordered (component, y, z) with the component fastest, followed by the tower points
(component, point). A stored value is ``v * slope + offset``. Tower points run down
from the grid bottom: ``z_k = z_bottom - k dz``. y is centred on 0.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from fowtsim.io.errors import InputFileError, require_file
from fowtsim.io.tables import atomic_path

_HEADER = struct.Struct("<h4l6f6fl")


@dataclass(frozen=True)
class TurbSimGrid:
    """The content of a ``.bts`` file in SI units.

    ``u`` has shape (nt, nz, ny, 3); ``tower`` (nt, n_tower, 3) at heights ``z_tower``.
    """

    y: np.ndarray
    z: np.ndarray
    dt: float
    u: np.ndarray
    hub_height: float
    hub_speed: float
    tower: np.ndarray
    z_tower: np.ndarray
    periodic: bool
    description: str = ""


def read_bts(path: str | Path) -> TurbSimGrid:
    """Read a TurbSim ``.bts`` file; a truncated or malformed file raises InputFileError."""
    p = require_file(path, "TurbSim .bts file")
    raw = p.read_bytes()
    if len(raw) < _HEADER.size:
        raise InputFileError(p, f"truncated: {len(raw)} bytes, the header alone needs {_HEADER.size}")
    (fmt, nz, ny, n_tower, nt, dz, dy, dt, u_hub, z_hub, z_bottom,
     s_u, o_u, s_v, o_v, s_w, o_w, n_char) = _HEADER.unpack_from(raw, 0)
    if fmt not in (7, 8):
        raise InputFileError(p, f"unknown format id {fmt} (7 or 8 expected): not a TurbSim full field")
    if min(nz, ny, nt) < 1 or n_tower < 0 or n_char < 0:
        raise InputFileError(p, f"bad dimensions nz={nz}, ny={ny}, n_tower={n_tower}, nt={nt}")
    start = _HEADER.size + n_char
    per_step = 3 * (ny * nz + n_tower)
    need = start + 2 * per_step * nt
    if len(raw) < need:
        raise InputFileError(p, f"truncated: {len(raw)} bytes, {need} expected for {nt} time steps "
                             f"of a {ny} x {nz} grid with {n_tower} tower points")
    description = raw[_HEADER.size:start].decode("ascii", errors="replace")
    data = np.frombuffer(raw, dtype="<i2", count=per_step * nt, offset=start).reshape(nt, per_step)
    slope = np.array([s_u, s_v, s_w], np.float32)
    offset = np.array([o_u, o_v, o_w], np.float32)
    if np.any(slope == 0):
        raise InputFileError(p, "zero scaling slope in the header")
    grid = data[:, : 3 * ny * nz].reshape(nt, nz, ny, 3)
    tower = data[:, 3 * ny * nz:].reshape(nt, n_tower, 3)
    u = ((grid.astype(np.float32) - offset) / slope).astype(np.float32)
    tw = ((tower.astype(np.float32) - offset) / slope).astype(np.float32)
    y = (np.arange(ny) - 0.5 * (ny - 1)) * dy
    z = z_bottom + np.arange(nz) * dz
    return TurbSimGrid(y=y, z=z, dt=float(dt), u=u, hub_height=float(z_hub),
                       hub_speed=float(u_hub), tower=tw, z_tower=z_bottom - np.arange(n_tower) * dz,
                       periodic=(fmt == 8), description=description)


def write_bts(grid: TurbSimGrid, path: str | Path) -> Path:
    """Write ``grid`` as a ``.bts`` file (int16 with per-component scaling), atomically."""
    nt, nz, ny, _ = grid.u.shape
    n_tower = grid.tower.shape[1] if grid.tower.size else 0
    dz = float(grid.z[1] - grid.z[0]) if nz > 1 else 1.0
    dy = float(grid.y[1] - grid.y[0]) if ny > 1 else 1.0
    if n_tower and not np.allclose(grid.z_tower, grid.z[0] - dz * np.arange(n_tower), atol=1e-3):
        raise ValueError("tower points must run down from the grid bottom in steps of the grid "
                         f"spacing dz = {dz:g} m (the .bts format stores no tower heights)")
    slope = np.empty(3, np.float32)
    offset = np.empty(3, np.float32)
    for k in range(3):
        values = [grid.u[..., k].ravel()] + ([grid.tower[..., k].ravel()] if n_tower else [])
        lo = float(min(v.min() for v in values))
        hi = float(max(v.max() for v in values))
        slope[k] = 65534.0 / (hi - lo) if hi > lo else 1.0
        offset[k] = -32767.0 - slope[k] * lo
    desc = (grid.description or "written by fowtsim").encode("ascii", errors="replace")
    header = _HEADER.pack(8 if grid.periodic else 7, nz, ny, n_tower, nt, dz, dy, grid.dt,
                          grid.hub_speed, grid.hub_height, float(grid.z[0]),
                          slope[0], offset[0], slope[1], offset[1], slope[2], offset[2], len(desc))

    def quantise(a: np.ndarray) -> np.ndarray:
        return np.clip(np.rint(a * slope + offset), -32768, 32767).astype("<i2")

    body = np.concatenate([quantise(grid.u).reshape(nt, -1),
                           quantise(grid.tower).reshape(nt, -1) if n_tower else np.zeros((nt, 0), "<i2")],
                          axis=1)
    with atomic_path(path) as tmp:
        with open(tmp, "wb") as fh:
            fh.write(header)
            fh.write(desc)
            fh.write(body.tobytes())
    return Path(path)
