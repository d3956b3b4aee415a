"""The vectorisable sine and cosine against numpy's (the C library's): within one unit in
the last place of a result of magnitude up to 1 (1.12e-16) over the angles an hour of waves
reaches and beyond, exact at the quadrant boundaries, and the right quadrant for negative
angles. Kind: reference (numpy)."""

from __future__ import annotations

import numpy as np
import pytest

from fowtsim._numerics import njit
from fowtsim._numerics.trig import sincos


@njit(cache=False)
def sincos_into(x, sin_out, cos_out):
    # a loop over many angles, as the wave excitation uses it
    for j in range(x.size):
        sin_out[j], cos_out[j] = sincos(x[j])


@pytest.mark.parametrize("half_width", [1.0, 100.0, 2.0e4, 8.0e5])
def test_within_one_ulp_of_numpy(half_width):
    x = np.random.default_rng(int(half_width)).uniform(-half_width, half_width, 200_000)
    s, c = np.empty_like(x), np.empty_like(x)
    sincos_into(x, s, c)
    assert np.abs(s - np.sin(x)).max() <= 1.12e-16
    assert np.abs(c - np.cos(x)).max() <= 1.12e-16


def test_quadrants_and_their_edges():
    k = np.arange(-4000, 4000)
    for shift in (0.0, 1e-9, -1e-9, 0.5, -0.5, np.pi / 4, -np.pi / 4):
        x = k * (np.pi / 2) + shift
        s, c = np.empty_like(x), np.empty_like(x)
        sincos_into(x, s, c)
        assert np.abs(s - np.sin(x)).max() <= 1.12e-16, shift
        assert np.abs(c - np.cos(x)).max() <= 1.12e-16, shift
    s, c = np.empty(3), np.empty(3)
    sincos_into(np.array([0.0, -np.pi / 2, np.pi]), s, c)
    np.testing.assert_allclose(s, [0.0, -1.0, 0.0], atol=2e-16)
    np.testing.assert_allclose(c, [1.0, 0.0, -1.0], atol=2e-16)
