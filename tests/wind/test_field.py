"""Wind-field interpolation and the rotor-disk average (Eqs. 32-33). Kind: analytical."""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import dblquad
from scipy.interpolate import RegularGridInterpolator

from fowtsim.wind.field import WindField, WindFieldError, rotor_average_series, steady_field

HUB, R_HUB, R_TIP = 150.0, 3.97, 120.97


def test_uniform_field_average_is_the_speed():
    field = steady_field(11.3, HUB, 0.0, duration=2.0, dt=0.5)
    hh, ra = rotor_average_series(field, HUB, R_HUB, R_TIP)
    np.testing.assert_allclose(hh, 11.3, rtol=1e-12)
    np.testing.assert_allclose(ra, 11.3, rtol=1e-12)


def test_power_law_average_matches_analytic_disk_average():
    alpha, v = 0.14, 12.0
    field = steady_field(v, HUB, alpha, n_points=21, duration=1.0)
    _, ra = rotor_average_series(field, HUB, R_HUB, R_TIP)
    area = np.pi * (R_TIP**2 - R_HUB**2)
    exact, _ = dblquad(lambda r, th: v * ((HUB + r * np.sin(th)) / HUB) ** alpha * r,
                       0.0, 2 * np.pi, R_HUB, R_TIP, epsabs=1e-10)
    exact /= area
    # bilinear interpolation of a concave profile on a 13 m grid is slightly low
    assert abs(ra[0] / exact - 1) < 1e-3
    assert ra[0] < v  # a concave profile averages below its hub value


def test_interpolation_is_exact_on_nodes_and_linear_between():
    rng = np.random.default_rng(3)
    y = np.linspace(-10, 10, 5)
    z = np.linspace(90, 110, 5)
    u = rng.normal(10, 1, (4, 5, 5, 3))
    f = WindField(y=y, z=z, dt=0.5, u=u, propagation_speed=10.0)
    got = f.sample(1.0, np.array([[0.0, y[1], z[3]]]))[0]
    np.testing.assert_allclose(got, u[2, 3, 1], rtol=1e-12)
    mid = f.sample(1.25, np.array([[0.0, 0.5 * (y[1] + y[2]), z[3]]]))[0]
    expected = 0.25 * (u[2, 3, 1] + u[2, 3, 2] + u[3, 3, 1] + u[3, 3, 2])
    np.testing.assert_allclose(mid, expected, rtol=1e-12)


def _scipy_reference(f: WindField, t: float, pts: np.ndarray) -> np.ndarray:
    """Trilinear interpolation by SciPy on the clamped (or time-wrapped) coordinates."""
    nt = f.n_steps
    tau = (t - pts[:, 0] / f.propagation_speed) / f.dt
    u, times = f.u, np.arange(nt, dtype=float)
    if f.periodic:  # append the first plane after the last so the wrap is a plain interval
        tau = np.mod(tau, nt)
        u, times = np.concatenate([u, u[:1]]), np.arange(nt + 1, dtype=float)
    tau = np.clip(tau, 0.0, times[-1])
    axes, coords = [times], [tau]
    for c, q in ((f.z, pts[:, 2]), (f.y, pts[:, 1])):
        if c.size > 1:
            axes.append(c)
            coords.append(np.clip(q, c[0], c[-1]))
    u = u.reshape((u.shape[0],) + tuple(c.size for c in axes[1:]) + (3,))
    return RegularGridInterpolator(axes, u, method="linear")(np.column_stack(coords))


@pytest.mark.parametrize("ny, nz, periodic", [(6, 5, False), (6, 5, True), (1, 5, False), (6, 1, True), (1, 1, False)])
def test_interpolation_matches_scipy_inside_outside_and_across_the_wrap(ny, nz, periodic):
    rng = np.random.default_rng(11)
    y = np.linspace(-20, 20, ny) if ny > 1 else np.array([0.0])
    z = np.linspace(80, 120, nz) if nz > 1 else np.array([100.0])
    f = WindField(y=y, z=z, dt=0.5, u=rng.normal(10, 2, (7, nz, ny, 3)).astype(np.float32),
                  propagation_speed=8.0, periodic=periodic)
    pts = np.column_stack([rng.uniform(-30, 30, 400), rng.uniform(-35, 35, 400), rng.uniform(60, 140, 400)])
    for t in (0.0, 1.3, 3.49, 4.9):  # 4.9 s reaches past the last plane (3.0 s; 3.5 s periodic)
        np.testing.assert_allclose(f.sample(t, pts), _scipy_reference(f, t, pts), rtol=1e-12, atol=1e-11)


def test_frozen_turbulence_shift_and_edges():
    y = np.linspace(-10, 10, 3)
    z = np.linspace(90, 110, 3)
    u = np.zeros((5, 3, 3, 3))
    u[..., 0] = np.arange(5)[:, None, None] + 8.0
    f = WindField(y=y, z=z, dt=1.0, u=u, propagation_speed=10.0)
    # 20 m downwind the plane of 2 s earlier arrives
    assert f.sample(3.0, np.array([[20.0, 0.0, 100.0]]))[0, 0] == pytest.approx(9.0)
    # outside the grid: the edge value, never zero
    assert f.sample(3.0, np.array([[0.0, 50.0, 300.0]]))[0, 0] == pytest.approx(11.0)


def test_bad_fields():
    with pytest.raises(WindFieldError, match="mean wind speed must be positive"):
        steady_field(-3.0, HUB)
    small = steady_field(10.0, HUB, width=100.0)
    with pytest.raises(WindFieldError, match="does not cover the rotor"):
        small.check_covers(0.0, HUB, R_TIP)
