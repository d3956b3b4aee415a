"""``_numerics.borrowed`` (issue 15): a struct of arrays whose arrays no longer own their
memory reads and writes the same memory and keeps its other members; its arrays have no
owner (numba's meminfo) for compiled code to count up and down."""

from __future__ import annotations

from typing import NamedTuple

import numpy as np
from numba import types
from numba.extending import intrinsic

from fowtsim._numerics import borrowed, njit


class Inner(NamedTuple):
    table: np.ndarray
    scale: float


class Outer(NamedTuple):
    values: np.ndarray
    inner: Inner
    count: int


@njit(cache=False)
def _add_through_borrowed(s):
    b = borrowed(s)
    for i in range(b.values.size):
        b.values[i] += b.inner.table[i] * b.inner.scale
    return b.count, b.values.sum()


@njit(cache=False)
def _scalar(x):
    return borrowed(x) + 1.0


def test_borrowed_arrays_are_the_same_memory_and_other_members_pass():
    values = np.arange(5.0)
    s = Outer(values, Inner(np.full(5, 2.0), 0.5), 7)
    count, total = _add_through_borrowed(s)
    assert count == 7
    assert np.array_equal(values, np.arange(5.0) + 1.0)  # written through the borrowed view
    assert total == values.sum()
    assert _scalar(2.0) == 3.0  # a value with no array comes back as it is


def _owner_typing(typingctx, array):
    def codegen(context, builder, signature, args):
        a = context.make_array(signature.args[0])(context, builder, args[0])
        return builder.ptrtoint(a.meminfo, context.get_value_type(types.intp))

    return types.intp(array), codegen


def _data_typing(typingctx, array):
    def codegen(context, builder, signature, args):
        a = context.make_array(signature.args[0])(context, builder, args[0])
        return builder.ptrtoint(a.data, context.get_value_type(types.intp))

    return types.intp(array), codegen


_owner = intrinsic(_owner_typing)  # the array's meminfo as an address, 0 for none
_data = intrinsic(_data_typing)


@njit(cache=False)
def _owners(s):
    b = borrowed(s)
    return (_owner(s.values), _owner(s.inner.table), _owner(b.values), _owner(b.inner.table),
            _data(s.values) == _data(b.values), _data(s.inner.table) == _data(b.inner.table))


def test_borrowed_arrays_own_nothing_and_point_at_the_same_data():
    s = Outer(np.arange(5.0), Inner(np.full(5, 2.0), 0.5), 7)
    owner, inner_owner, borrowed_owner, borrowed_inner_owner, same, same_inner = _owners(s)
    assert owner != 0 and inner_owner != 0  # what numba counts for an array from Python
    assert borrowed_owner == 0 and borrowed_inner_owner == 0  # nested tuples' arrays too
    assert same and same_inner
