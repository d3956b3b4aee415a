"""Accumulating a force and its moment about the reference point."""

from __future__ import annotations

from fowtsim._numerics.jit import njit


@njit(inline="always")
def add_force(out, px, py, pz, fx, fy, fz):
    """``out[:3] += f`` and ``out[3:6] += p x f`` for a force f applied at p."""
    out[0] += fx
    out[1] += fy
    out[2] += fz
    mx, my, mz = moment(px, py, pz, fx, fy, fz)
    out[3] += mx
    out[4] += my
    out[5] += mz


@njit(inline="always")
def add_forces(points, out):
    """:func:`add_force` of each row ``(px, py, pz, fx, fy, fz)`` of ``points`` (n, 6), in
    the rows' order (the same sums as adding each force where it is made). The sums are
    kept in registers (:func:`wrench_plus`): through ``out``'s memory each waited on its
    store (the radiation memory's sum, the same pattern, ran 2.7 times faster so)."""
    w = (out[0], out[1], out[2], out[3], out[4], out[5])
    for k in range(points.shape[0]):
        w = wrench_plus(w, points[k, 0], points[k, 1], points[k, 2], points[k, 3], points[k, 4], points[k, 5])
    out[0], out[1], out[2], out[3], out[4], out[5] = w


@njit(inline="always")
def wrench_plus(w, px, py, pz, fx, fy, fz):
    """The running sums ``w`` (Fx, Fy, Fz, Mx, My, Mz) with a force f applied at p added:
    ``w + (f, p x f)``, a tuple, so that a loop keeps its sums in registers."""
    mx, my, mz = moment(px, py, pz, fx, fy, fz)
    return w[0] + fx, w[1] + fy, w[2] + fz, w[3] + mx, w[4] + my, w[5] + mz


@njit(inline="always")
def moment(px, py, pz, fx, fy, fz):
    """``p x f``, the moment about the reference point of a force f applied at p."""
    return py * fz - pz * fy, pz * fx - px * fz, px * fy - py * fx
