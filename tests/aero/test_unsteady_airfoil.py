"""Unsteady airfoil aerodynamics (Hansen-Gaunaa-Madsen, AeroDyn's UA_Mod 4) against the
analytic solutions of its filters (the Wagner-type indicial lift, the separation point's
lag), its steady and zero-time-constant limits, the transport of the states with the
blades, and its construction of the separation function. Kind: analytic."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from fowtsim.aero import bemt
from fowtsim.aero.rotor import RotorDisk
from fowtsim.aero.steady import shaft_to_inertial
from fowtsim.aero.unsteady_airfoil import (X1, X2, X4, UnsteadyAirfoil, airfoil_station, lag_step,
                                           separation_tables)
from fowtsim.errors import ModelError
from fowtsim.sim.rotor import rotor_aero_step, rotor_arrays
from fowtsim.wind.field import steady_field

N_T = 12
OUTER = 16   # of 20 stations: attached flow at these angles
INNER = 6    # a thick aerofoil, separating above about 8 deg


def _disk(iea15, airfoil):
    return RotorDisk.from_rotor(iea15.rotor, 20, N_T).with_airfoil(airfoil)


def _sectors(alpha, speed, theta=0.1):
    """A station's sector solutions at angles of attack ``alpha`` (per sector or one)."""
    src = np.zeros((N_T, bemt.N_OUT))
    src[:, bemt.OUT_ALPHA] = alpha
    phi = src[:, bemt.OUT_ALPHA] + theta
    src[:, bemt.OUT_PHI] = phi
    src[:, bemt.OUT_SIN] = np.sin(phi)
    src[:, bemt.OUT_COS] = np.cos(phi)
    src[:, bemt.OUT_W] = speed
    return src


def _lift(state, i, src):
    """C_l of the loads: the normal and tangential coefficients rotated back by phi."""
    out = state.sectors[i]
    return out[:, bemt.OUT_CN] * src[:, bemt.OUT_COS] + out[:, bemt.OUT_CT] * src[:, bemt.OUT_SIN]


class _Station:
    """One station's states stepped through the kernel by hand (the two slots swapped as
    the rotor's clock swaps them)."""

    def __init__(self, disk, i, src, omega=0.0):
        self.disk, self.i, self.omega = disk, i, omega
        self.state = disk.airfoil_state()
        self.polars = disk.polars.station(i)
        self.old, self.new = 0, 1
        airfoil_station(i, src, self.state, 0, 1, -1.0, omega, 0.0, self.polars)

    def step(self, src, h):
        self.old, self.new = self.new, self.old
        airfoil_station(self.i, src, self.state, self.old, self.new, h, self.omega, 0.0, self.polars)
        return self.state.x[self.new, self.i]


@pytest.mark.parametrize("h, tau", [(0.025, 0.3), (0.5, 0.2), (2.0, 5.0)])
def test_one_lag_step_is_the_exact_solution_for_a_ramp(h, tau):
    y0, u0, u1 = 0.4, 1.3, -0.7
    sol = solve_ivp(lambda t, y: [(u0 + (u1 - u0) * t / h - y[0]) / tau], (0.0, h), [y0], rtol=1e-12, atol=1e-14,
                    method="DOP853")
    assert lag_step(y0, u0, u1, h, tau) == pytest.approx(sol.y[0, -1], abs=1e-11)
    assert lag_step(y0, u0, u1, h, 0.0) == u1  # no lag
    assert lag_step(y0, u0, u1, 0.0, tau) == y0  # no time


def test_a_step_in_angle_of_attack_gives_the_indicial_lift(iea15):
    """Attached flow, alpha 2 -> 4 deg within one (short) step, then held: the effective
    angle is alpha - d_alpha (A1 e^(-b1 t / T_u) + A2 e^(-b2 t / T_u)), and with the
    boundary-layer and separation lags off the lift is the static polar's at it."""
    model = UnsteadyAirfoil("hgm", tf0=0.0, tp0=0.0)
    disk = _disk(iea15, model)
    speed = 60.0
    a, b = math.radians(2.0), math.radians(4.0)
    station = _Station(disk, OUTER, _sectors(a, speed))
    src = _sectors(b, speed)
    h0, h = 1e-7, 0.01
    station.step(src, h0)
    tu = 0.5 * disk.chord[OUTER] / speed
    t = h0
    cl_grid, alpha_grid = disk.polars.cl[OUTER], disk.polars.alpha
    worst = 0.0
    for _ in range(300):
        x = station.step(src, h)
        t += h
        s = (t - 0.5 * h0) / tu  # from the middle of the input's ramp: exact to O(h0^2)
        want = b - (b - a) * (model.a1 * math.exp(-model.b1 * s) + model.a2 * math.exp(-model.b2 * s))
        alpha_e = (1 - model.a1 - model.a2) * b + x[:, X1] + x[:, X2]
        worst = max(worst, float(np.max(np.abs(alpha_e - want))))
        np.testing.assert_allclose(_lift(station.state, OUTER, src), np.interp(want, alpha_grid, cl_grid),
                                   atol=1e-6)
    assert worst < 1e-10


def test_the_separation_point_lags_with_its_time_constant(iea15):
    """Separated flow at a thick station, alpha 10 -> 14 deg, the circulatory and pressure
    lags off: x4 relaxes from f_st(10 deg) to f_st(14 deg) with T_f = T_f0 T_u."""
    model = UnsteadyAirfoil("hgm", a1=0.0, a2=0.0, tp0=0.0, tf0=3.0)
    disk = _disk(iea15, model)
    speed = 30.0
    a, b = math.radians(10.0), math.radians(14.0)
    station = _Station(disk, INNER, _sectors(a, speed))
    f_st = separation_tables(disk.polars).f_st[INNER]
    fa, fb = (np.interp(x, disk.polars.alpha, f_st) for x in (a, b))
    assert fa - fb > 0.05  # the flow separates further between the two
    src = _sectors(b, speed)
    h0, h = 1e-7, 0.005
    station.step(src, h0)
    tf = model.tf0 * 0.5 * disk.chord[INNER] / speed
    t = h0
    for _ in range(200):
        x = station.step(src, h)
        t += h
        np.testing.assert_allclose(x[:, X4], fb + (fa - fb) * math.exp(-(t - 0.5 * h0) / tf), atol=1e-8)


def _disk_history(iea15, airfoil, tilt, pitch_of_t, omega_of_t, n_steps, dt=0.025):
    rotor = iea15.rotor
    disk = _disk(iea15, airfoil)
    wind = steady_field(11.0, rotor.hub_height, 0.0, duration=1.0, dt=1.0)
    arrays = rotor_arrays(disk, wind, shaft_to_inertial(tilt), np.array([rotor.apex_offset[0], 0.0, rotor.hub_height]))
    hub = np.empty((n_steps + 1, 6))
    for n in range(n_steps + 1):
        rotor_aero_step(n * dt, omega_of_t(n * dt), pitch_of_t(n * dt), n > 0, arrays)
        hub[n] = arrays.work.hub
    return hub


def test_steady_axisymmetric_flow_gives_the_static_loads(iea15):
    """No tilt, uniform wind, constant speed and pitch: every section sees a steady angle of
    attack, so the unsteady model returns the static loads at every step."""
    args = (0.0, lambda t: math.radians(1.0), lambda t: 0.7, 200)
    static = _disk_history(iea15, UnsteadyAirfoil(), *args)
    unsteady = _disk_history(iea15, UnsteadyAirfoil("hgm"), *args)
    np.testing.assert_allclose(unsteady, static, rtol=1e-12, atol=1e-9 * np.max(np.abs(static)))


def test_zero_time_constants_give_the_static_loads(iea15):
    """Every lag zero: the loads are the static polars' for any history of the angle of
    attack (here the tilted rotor accelerating, at constant pitch: no pitching rate)."""
    args = (math.radians(6.0), lambda t: math.radians(1.0), lambda t: 0.5 + 0.1 * t, 120)
    static = _disk_history(iea15, UnsteadyAirfoil(), *args)
    instant = _disk_history(iea15, UnsteadyAirfoil("hgm", a1=0.0, a2=0.0, tf0=0.0, tp0=0.0), *args)
    np.testing.assert_allclose(instant, static, rtol=1e-11, atol=1e-9 * np.max(np.abs(static)))


def test_pitch_step_loads_dip_then_lag_then_settle(iea15):
    """Pitch 0 -> 2 deg within one step at constant speed and wind: the pitching rate's
    non-circulatory lift unloads the rotor beyond its new static thrust during the step,
    then the circulatory lift lags (thrust above the new static value) and relaxes to it
    (AeroDyn's theory: the lift's indicial response to a step in pitch)."""
    pitch = lambda t: 0.0 if t < 0.1 else math.radians(2.0)  # noqa: E731
    args = (0.0, pitch, lambda t: 0.7, 400)
    static = _disk_history(iea15, UnsteadyAirfoil(), *args)[:, 0]
    unsteady = _disk_history(iea15, UnsteadyAirfoil("hgm"), *args)[:, 0]
    k = 4  # the step 3 -> 4 carries the pitch change
    assert unsteady[k - 1] == pytest.approx(static[k - 1], rel=1e-10)  # steady before: rounding only
    drop = static[k - 1] - static[-1]
    assert drop > 0
    assert unsteady[k] < static[-1] - 0.2 * drop
    assert unsteady[k + 1] > static[-1] + 0.05 * drop
    # within a second (T_u / b1 is below 0.35 s on the outer half) to 1 % of the change, then
    # the inner, separated sections' slower lags settle
    assert np.all(np.abs(unsteady[k + 40:] - static[-1]) < 0.01 * drop)
    assert unsteady[-1] == pytest.approx(static[-1], rel=1e-6)


def test_the_states_travel_with_the_blades(iea15):
    """A rotor speed that moves the blades exactly one sector per step and lags too long to
    act within it: the circulatory states arrive one sector on, unchanged."""
    model = UnsteadyAirfoil("hgm", b1=1e-9, b2=1e-9)
    disk = _disk(iea15, model)
    h = 0.02
    omega = 2.0 * math.pi / (N_T * h)
    src = _sectors(np.radians(np.linspace(1.0, 6.0, N_T)), 60.0)
    station = _Station(disk, OUTER, src, omega)
    before = station.state.x[station.new, OUTER].copy()
    after = station.step(src, h)
    np.testing.assert_allclose(after[:, X1], np.roll(before[:, X1], 1), rtol=1e-8)
    np.testing.assert_allclose(after[:, X2], np.roll(before[:, X2], 1), rtol=1e-8)


def test_separation_function_construction(iea15):
    """f_st is 1 at the zero-lift angle, reproduces the static lift with the fully
    separated lift, and is 0 from where it first reaches 0; cylinders keep the static polars."""
    disk = _disk(iea15, UnsteadyAirfoil("hgm"))
    tables = separation_tables(disk.polars)
    alpha = disk.polars.alpha
    assert not tables.active[0]  # the root cylinder
    for i in (INNER, OUTER):
        assert tables.active[i]
        # thin-aerofoil 2 pi, raised by thickness: 2 pi (1 + 0.77 t/c) up to t/c = 0.5
        assert 4.0 < tables.lift_slope[i] < 2 * math.pi * (1 + 0.77 * 0.5)
        a0 = tables.alpha_zero[i]
        assert np.interp(a0, alpha, disk.polars.cl[i]) == pytest.approx(0.0, abs=1e-12)
        f = tables.f_st[i]
        assert np.interp(a0, alpha, f) > 0.99
        assert np.all((f >= 0) & (f <= 1))
        # beyond stall and round to +-180 deg the flow is fully separated
        assert np.all(f[np.abs(alpha - a0) > math.radians(60.0)] == 0.0)
        # C_l = C_l,inv f + C_l,fs (1 - f) where 0 < f < 1: C_l,fs from the split
        inviscid = tables.lift_slope[i] * (alpha - a0)
        partial = (f > 0) & (f < 1)
        fs = inviscid - tables.lift_split[i]
        np.testing.assert_allclose((inviscid * f + fs * (1 - f))[partial], disk.polars.cl[i][partial], atol=1e-12)


@pytest.mark.parametrize("kwargs, match", [({"model": "beddoes"}, "one of"), ({"b1": 0.0}, "b1"),
                                           ({"a1": 0.6, "a2": 0.6}, "a1 \\+ a2"), ({"tf0": -1.0}, "tf0"),
                                           ({"cutout_deg": 3.0}, "cutout")])
def test_bad_parameters_are_refused(kwargs, match):
    with pytest.raises(ModelError, match=match):
        UnsteadyAirfoil(**{"model": "hgm", **kwargs})
