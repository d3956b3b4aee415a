"""Element solver: robustness over every input a simulation can produce, the paper's
convergence criterion, warm start = cold start, and physical signs. Kind: analytical."""

from __future__ import annotations

import math

import numpy as np
import pytest

from fowtsim.aero import bemt
from fowtsim.aero.rotor import RotorDisk


@pytest.fixture(scope="module")
def disk(iea15):
    return RotorDisk.from_rotor(iea15.rotor, 50, 36)


def _station(disk, i):
    return dict(sigma_p=disk.sigma_p[i], c_tip=disk.c_tip[i], c_hub=disk.c_hub[i],
                table=disk.polars, row=i)


def _solve(disk, i, vx, vy, pitch, **kw):
    out, phi, slope, n = bemt.solve_sectors(vx, vy, disk.twist[i] + pitch, **_station(disk, i), **kw)
    return out, phi, slope, n


def test_no_nan_over_dense_random_inputs(disk):
    """Seeded sweep incl. zero/negative inflow, zero/high/reversed rotation, pitch -5..90 deg."""
    rng = np.random.default_rng(20261213)
    n = 4000
    for i in (0, 5, 25, 45, 49):
        vx = rng.uniform(-30.0, 40.0, n)
        omega = rng.uniform(-0.5, 3.0, n)
        vy = omega * disk.r[i] + rng.uniform(-20, 20, n)
        vx[::17] = 0.0
        vy[::13] = 0.0
        vx[::31] = 0.0
        vy[::31] = 0.0  # both zero: no relative flow
        pitch = np.deg2rad(rng.uniform(-5.0, 90.0, n))
        for k in range(n):
            out, *_ = _solve(disk, i, vx[k:k + 1], vy[k:k + 1], pitch[k])
            assert np.all(np.isfinite(out)), (i, vx[k], vy[k], pitch[k], out)
            assert out[0, bemt.OUT_W] >= 0.0


def test_convergence_meets_paper_criterion(disk):
    """a and a' satisfy Eq. (3) and match an independent fixed-point check to 1e-6."""
    for i in (3, 20, 40, 48):
        for vx, omega, pitch in ((8.0, 0.6, 0.0), (11.0, 0.79, 0.05), (20.0, 0.79, 0.3)):
            vy = omega * disk.r[i]
            out, *_ = _solve(disk, i, [vx], [vy], pitch)
            phi, a, ap = out[0, bemt.OUT_PHI], out[0, bemt.OUT_A], out[0, bemt.OUT_AP]
            # Eq. (3): tan(phi) = Vx (1 - a) / (Vy (1 + a'))
            lhs = math.sin(phi) * vy * (1 + ap)
            rhs = math.cos(phi) * vx * (1 - a)
            assert abs(lhs - rhs) / math.hypot(vx, vy) < 1e-6
            # momentum: a from Cn, F at the converged phi (momentum region)
            cn, F = out[0, bemt.OUT_CN], out[0, bemt.OUT_F]
            k = disk.sigma_p[i] * cn / (4 * F * math.sin(phi) ** 2)
            if k <= 2 / 3:
                assert abs(a - k / (1 + k)) < 1e-6


def test_warm_start_equals_cold_start(disk):
    """Solutions warm-started from a nearby inflow agree with cold solutions to 1e-6."""
    rng = np.random.default_rng(7)
    for i in (2, 15, 30, 45, 49):
        n = 36
        vx0 = rng.uniform(5, 20, n)
        vy0 = 0.79 * disk.r[i] + rng.uniform(-3, 3, n)
        pitch = np.deg2rad(8.0)
        prev, phi_s, slope_s, _ = _solve(disk, i, vx0, vy0, pitch)
        vx1 = vx0 + rng.normal(0, 0.2, n)
        vy1 = vy0 + rng.normal(0, 0.2, n)
        warm, *_ , n_warm = _solve(disk, i, vx1, vy1, pitch, phi_state=phi_s, slope_state=slope_s,
                                   previous=prev, warm=True)
        cold, *_, n_cold = _solve(disk, i, vx1, vy1, pitch)
        for key in (bemt.OUT_A, bemt.OUT_AP, bemt.OUT_PHI):
            np.testing.assert_allclose(warm[:, key], cold[:, key], atol=1e-6, rtol=0)
        np.testing.assert_allclose(warm[:, bemt.OUT_CN], cold[:, bemt.OUT_CN], atol=1e-6)
        assert n_warm < 0.6 * n_cold  # the warm start does save work


def test_physical_signs(disk):
    i = 30
    # parked rotor, feathered, wind from upstream: drag pushes downwind, no rotation needed
    out, *_ = _solve(disk, i, [15.0], [0.0], np.deg2rad(90.0))
    assert out[0, bemt.OUT_W] > 0 and out[0, bemt.OUT_CN] > 0
    # reversed axial flow on a spinning rotor: the normal force points upwind
    out, *_ = _solve(disk, i, [-10.0], [0.79 * disk.r[i]], 0.0)
    assert out[0, bemt.OUT_CN] * out[0, bemt.OUT_W] ** 2 < 0
    # no flow at all: no load
    out, *_ = _solve(disk, i, [0.0], [0.0], 0.0)
    assert out[0, bemt.OUT_W] == 0.0
    # normal operation: thrust downwind and driving torque
    out, *_ = _solve(disk, i, [10.0], [0.7 * disk.r[i]], 0.0)
    assert out[0, bemt.OUT_CN] > 0 and out[0, bemt.OUT_CT] > 0
    assert 0.0 < out[0, bemt.OUT_A] < 0.5


def test_counters_report_work(disk):
    out, _, _, n = _solve(disk, 10, [10.0], [30.0], 0.0)
    assert n >= 3  # a cold solve scans a bracket and refines it


def test_loss_factor_against_prandtl():
    """The tabulated loss factor F = F_tip F_hub against (2/pi) acos(exp(-c / |sin phi|)) for
    each loss, over the station constants of a blade (tip and hub ends included) and every
    |sin phi| from 0 to 1, on both sides of the table's switch at c / |sin phi| = 0.5."""
    c = np.concatenate([np.geomspace(1e-3, 29.9, 400), [0.0, 0.015, 0.5, 2.0, 30.0, np.inf]])
    s = np.concatenate([np.linspace(0.0, 1.0, 2001), np.geomspace(1e-6, 1.0, 500)])
    C, S = np.meshgrid(c, s)

    def exact(c, s):
        with np.errstate(divide="ignore", invalid="ignore"):
            f = c / s
        return np.where(f < 30.0, 2.0 / np.pi * np.arccos(np.exp(-np.where(f < 30.0, f, 0.0))), 1.0)

    for c_hub in (np.inf, 0.44, 3.1):
        got = np.array([bemt._loss_factor(ct, c_hub, sv) for ct, sv in zip(C.ravel(), S.ravel())])
        want = np.maximum(exact(C.ravel(), S.ravel()) * exact(c_hub, S.ravel()), 1e-12)
        assert np.all(np.isfinite(got))
        assert np.max(np.abs(got - want)) < 2e-8


def test_warm_start_rotation_series_against_arcsin():
    """The warm start's rotation to the predicted inflow angle (a series, in place of atan2,
    up to _SMALL_ROTATION rad) is within one unit in the last place of the C library's asin;
    the first term it omits is below 1.1e-19 of the angle. The reference is ``math.asin``, not
    numpy's arcsin: numpy takes its own SIMD arcsin where the CPU has AVX-512 (0.71 units from
    the exact value against the C library's 0.51, measured 2026-12-25 against long double), so
    numpy's answer depends on the host; where it has no AVX-512 numpy calls the C library."""
    x = np.concatenate([np.linspace(-bemt._SMALL_ROTATION, bemt._SMALL_ROTATION, 4001),
                        np.geomspace(1e-12, bemt._SMALL_ROTATION, 500)])
    got = np.array([bemt._asin_small(float(v)) for v in x])
    want = np.array([math.asin(float(v)) for v in x])
    assert np.all(np.abs(got - want) <= np.spacing(np.abs(want)))
    omitted = 429.0 / 30720.0 * bemt._SMALL_ROTATION ** 14  # the x**15 term over x
    assert omitted < 1.1e-19


def test_innermost_station_stays_warm(disk):
    """At the innermost station (the cylinder at r = 5.1 m, V_y of 3-5 m/s, the inflow angle
    moving 0.01-0.03 rad a step) the Newton step from the warm start lands inside the step
    test with a residual just beyond the acceptance bound; one more secant step finishes
    it, where a cold solve took some twelve evaluations more (3.7 a sector over this
    sequence until 2026-12-22; 2.3 since). The roots are Brent's to 1e-7 rad."""
    i = 0
    rng = np.random.default_rng(11)
    n, steps = 36, 40
    vx = rng.uniform(11.0, 13.0, n)
    vy = rng.uniform(2.7, 5.5, n)
    prev, phi_s, slope_s, _ = _solve(disk, i, vx, vy, 0.0)
    n_warm = 0
    for _ in range(steps):
        vx = vx + rng.normal(0, 0.15, n)
        vy = np.clip(vy + rng.normal(0, 0.15, n), 2.5, 6.0)
        warm, phi_s, slope_s, n_evals = _solve(disk, i, vx, vy, 0.0, phi_state=phi_s, slope_state=slope_s,
                                              previous=prev, warm=True)
        cold, *_ = _solve(disk, i, vx, vy, 0.0)
        np.testing.assert_allclose(warm[:, bemt.OUT_PHI], cold[:, bemt.OUT_PHI], atol=1e-7, rtol=0)
        n_warm += n_evals
        prev = warm
    assert n_warm / (steps * n) < 3.0
