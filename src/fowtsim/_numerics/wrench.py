"""Accumulating a force and its moment about the reference point."""

from __future__ import annotations

from fowtsim._numerics.jit import njit


@njit(inline="always")
def add_force(out, px, py, pz, fx, fy, fz):
    """``out[:3] += f`` and ``out[3:6] += p x f`` for a force f applied at p."""
    out[0] += fx
    out[1] += fy
    out[2] += fz
    out[3] += py * fz - pz * fy
    out[4] += pz * fx - px * fz
    out[5] += px * fy - py * fx
