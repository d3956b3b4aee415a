"""Waves: dispersion, Airy kinematics (analytic), JONSWAP statistics, seeds, bad input."""

from __future__ import annotations

import numpy as np
import pytest

from fowtsim.waves import WaveInputError, WaveRealisation, jonswap, wave_number

G = 9.80665


def test_dispersion_relation_holds_in_finite_and_deep_water():
    omega = np.array([0.05, 0.2, 0.5, 1.0, 3.0])
    for depth in (10.0, 200.0):
        k = wave_number(omega, depth, G)
        np.testing.assert_allclose(G * k * np.tanh(k * depth), omega**2, rtol=1e-10)
    np.testing.assert_allclose(wave_number(omega, np.inf, G), omega**2 / G)


def test_airy_kinematics_match_linear_theory():
    h, T, H, depth = 2.0, 9.0, 2.0, 60.0
    w = WaveRealisation.regular(H, T, depth=depth)
    om, k = 2 * np.pi / T, w.wave_number[0]
    pts = np.array([[0.0, 0.0, -5.0], [12.0, 3.0, -30.0], [0.0, 0.0, 1.0]])
    dt = T / 40
    vel = w.velocity_series(pts, 40, dt)
    t = np.arange(40) * dt
    for p, z in enumerate(pts[:, 2]):
        if z > 0:
            assert np.all(vel[:, p] == 0.0)  # above the still-water level: no water
            continue
        theta = om * t - k * pts[p, 0]
        u = H / 2 * om * np.cosh(k * (z + depth)) / np.sinh(k * depth) * np.cos(theta)
        ww = H / 2 * om * np.sinh(k * (z + depth)) / np.sinh(k * depth) * -np.sin(theta)
        np.testing.assert_allclose(vel[:, p, 0], u, atol=1e-12)
        np.testing.assert_allclose(vel[:, p, 2], ww, atol=1e-12)
    np.testing.assert_allclose(w.elevation(t), H / 2 * np.cos(om * t), atol=1e-12)
    del h


def test_jonswap_sea_has_the_requested_hs_and_does_not_repeat():
    dt = 13.1 / 200
    w = WaveRealisation.irregular_jonswap(8.5, 13.1, gamma=2.75, duration=3600.0, dt=dt, seed=3)
    assert w.repeat_period >= 3600.0
    m0 = np.sum(w.amplitude**2) / 2
    assert 4 * np.sqrt(m0) == pytest.approx(8.5, rel=0.01)
    eta = w.elevation_series(int(3600 / dt), dt)
    assert 4 * eta.std() == pytest.approx(8.5, rel=0.03)
    # the spectrum integrates to Hs^2/16 (IEC normalisation)
    om = np.linspace(0.01, 6.0, 20000)
    assert np.trapezoid(jonswap(om, 8.5, 13.1, 2.75), om) == pytest.approx(8.5**2 / 16, rel=0.01)
    same = WaveRealisation.irregular_jonswap(8.5, 13.1, duration=3600.0, dt=dt, seed=3)
    other = WaveRealisation.irregular_jonswap(8.5, 13.1, duration=3600.0, dt=dt, seed=4)
    np.testing.assert_array_equal(same.phase, w.phase)
    assert not np.allclose(other.phase, w.phase)


def test_fft_and_direct_sums_agree():
    dt = 0.1
    w = WaveRealisation.irregular_jonswap(3.0, 9.0, duration=200.0, dt=dt, seed=1, depth=50.0)
    direct = WaveRealisation(w.omega, w.amplitude, w.phase, w.wave_number, w.heading, w.depth)
    pts = np.array([[5.0, -2.0, -8.0]])
    np.testing.assert_allclose(w.velocity_series(pts, 500, dt), direct.velocity_series(pts, 500, dt),
                               atol=1e-10)


@pytest.mark.parametrize("call, key", [
    (lambda: WaveRealisation.regular(-1.0, 10.0), "height"),
    (lambda: WaveRealisation.regular(1.0, 0.0), "period"),
    (lambda: WaveRealisation.irregular_jonswap(-2, 10, duration=10, dt=0.1, seed=1), "hs"),
    (lambda: WaveRealisation.irregular_jonswap(2, 10, gamma=0.5, duration=10, dt=0.1, seed=1), "gamma"),
    (lambda: WaveRealisation.regular(1.0, 10.0, depth=-5.0), "depth"),
])
def test_impossible_sea_states_are_rejected(call, key):
    with pytest.raises(WaveInputError, match=key):
        call()
