"""Division by a constant with one product and one FMA (``fowtsim._numerics.division``):
the same double as the division itself for every divisor the kernels use. Kind: exact."""

import numpy as np
import pytest

from fowtsim._numerics import njit
from fowtsim._numerics.division import divide_by, reciprocal_pair
from fowtsim.aero import bemt

# the divisors of the BEMT's series (_rotate_small)
DIVISORS = (6.0, 12.0, 20.0, 30.0, 42.0)


@njit(cache=False)
def _mismatches(x, y, z_h, z_l):
    bad = 0
    for i in range(x.size):
        if divide_by(x[i], z_h, z_l) != x[i] / y:
            bad += 1
    return bad


@pytest.mark.parametrize("y", DIVISORS)
def test_divide_by_is_the_division(y):
    """10^8 quotients each: random mantissas over the exponents the kernels see (1e-40 to
    1e-3, the squared secant steps) and a sweep of mantissas from 1 up."""
    rng = np.random.default_rng(int(y))
    z_h, z_l = reciprocal_pair(y)
    bad = 0
    for _ in range(8):
        bad += _mismatches(np.exp(rng.uniform(np.log(1e-40), np.log(1e-3), 10_000_000)), y, z_h, z_l)
    bad += _mismatches(1.0 + np.arange(20_000_000) * (7919 * 2.0**-52), y, z_h, z_l)
    assert bad == 0


def test_the_pair_is_the_reciprocal():
    z_h, z_l = reciprocal_pair(6.0)
    assert z_h == 1.0 / 6.0
    assert 0 < abs(z_l) <= 0.5 * np.spacing(z_h)
    assert reciprocal_pair(4.0) == (0.25, 0.0)  # a power of two is exact
    with pytest.raises(ValueError):
        reciprocal_pair(0.0)


def _rotate_by_division(s0, c0, d):
    # the series of bemt._rotate_small as it was written with divisions (Python floats: the
    # same correctly rounded IEEE operations as the compiled code)
    d2 = d * d
    sd = d * (1.0 - d2 / 6.0 * (1.0 - d2 / 20.0 * (1.0 - d2 / 42.0)))
    cd = 1.0 - d2 / 2.0 * (1.0 - d2 / 12.0 * (1.0 - d2 / 30.0))
    return s0 * cd + c0 * sd, c0 * cd - s0 * sd


@njit(cache=False)
def _rotate_all(s0, c0, d, out):
    for i in range(d.size):
        out[i, 0], out[i, 1] = bemt._rotate_small(s0[i], c0[i], d[i])


def test_rotate_small_is_the_series_with_divisions():
    rng = np.random.default_rng(3)
    n = 200_000
    phi = rng.uniform(-np.pi, np.pi, n)
    d = rng.uniform(-bemt._SMALL_STEP, bemt._SMALL_STEP, n) * 10.0 ** rng.uniform(-12, 0, n)
    out = np.empty((n, 2))
    _rotate_all(np.sin(phi), np.cos(phi), d, out)
    expected = np.array([_rotate_by_division(s, c, x) for s, c, x in zip(np.sin(phi), np.cos(phi), d)])
    assert np.array_equal(out, expected)
