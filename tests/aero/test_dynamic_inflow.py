"""Dynamic inflow (Øye's filter, AeroDyn's DBEMT) against the analytic solution of its two
filters, its steady and zero-time-constant limits, and tau1 against its formula. Kind:
analytic."""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from fowtsim.aero import bemt
from fowtsim.aero.dynamic_inflow import OYE_K, DynamicInflow, oye_step
from fowtsim.aero.rotor import RotorDisk
from fowtsim.aero.steady import shaft_to_inertial
from fowtsim.sim.rotor import rotor_aero_step, rotor_arrays
from fowtsim.wind.field import steady_field

WIND, OMEGA = 10.0, 0.65   # m/s, rad/s: below rated, TSR about 7.8
DT = 0.025


def _oye_reference(x0, w0, u, u_dot, t_end, tau1, tau2, k):
    """The two filters in their original form, tau1 w_int' + w_int = u + k tau1 u' and
    tau2 w' + w = w_int, integrated by scipy to 1e-12; returns (x = w_int - k u, w) at
    the end."""
    def rhs(t, y):
        w_int, w = y
        return [(u(t) + k * tau1 * u_dot(t) - w_int) / tau1, (w_int - w) / tau2]
    sol = solve_ivp(rhs, (0.0, t_end), [x0 + k * u(0.0), w0], rtol=1e-12, atol=1e-14, method="DOP853")
    return sol.y[0, -1] - k * u(t_end), sol.y[1, -1]


@pytest.mark.parametrize("h, tau1", [(0.025, 12.0), (0.5, 3.0), (2.0, 1.0)])
def test_one_step_is_the_exact_solution_for_a_ramp(h, tau1):
    tau2 = 0.3 * tau1
    u0, u1, x0, w0 = 1.3, 0.7, 0.5, 1.1
    x1, w1 = oye_step(x0, w0, u0, u1, h, tau1, tau2, OYE_K)
    ref = _oye_reference(x0, w0, lambda t: u0 + (u1 - u0) * t / h, lambda t: (u1 - u0) / h, h, tau1, tau2, OYE_K)
    assert x1 == pytest.approx(ref[0], abs=1e-10)
    assert w1 == pytest.approx(ref[1], abs=1e-10)


def test_a_step_in_the_input_relaxes_with_both_time_constants():
    """Analytic step response: w = u1 - (1 - k) D tau1/(tau1 - tau2) e^(-t/tau1)
    - (k - (1 - k) tau2/(tau1 - tau2)) D e^(-t/tau2), D = u1 - u0 (the k-term of the
    first filter passes a fraction k of the step at once)."""
    tau1, tau2, k, u0, u1 = 10.0, 2.5, OYE_K, 2.0, 1.0
    d = u1 - u0
    x, w = (1 - k) * u0, u0
    h = 1e-6  # the step: a ramp this short
    x, w = oye_step(x, w, u0, u1, h, tau1, tau2, k)
    t = h
    for _ in range(400):
        x, w = oye_step(x, w, u1, u1, 0.1, tau1, tau2, k)
        t += 0.1
        c1 = -(1 - k) * d * tau1 / (tau1 - tau2)
        want = u1 + c1 * math.exp(-t / tau1) + (-d - c1) * math.exp(-t / tau2)
        assert w == pytest.approx(want, abs=1e-6)


def _rotor(inflow: DynamicInflow, iea15):
    disk = RotorDisk.from_rotor(iea15.rotor, 20, 12, inflow=inflow)
    rotor = iea15.rotor
    wind = steady_field(WIND, rotor.hub_height, 0.0, duration=1.0, dt=1.0)
    arrays = rotor_arrays(disk, wind, shaft_to_inertial(rotor.shaft_tilt),
                          np.array([rotor.apex_offset[0], 0.0, rotor.hub_height]))
    return disk, arrays


def _pitch_history(inflow, iea15, pitch_of_t, n_steps):
    disk, rotor = _rotor(inflow, iea15)
    thrust, induced = np.empty(n_steps + 1), np.empty((n_steps + 1,) + (disk.n_radial, disk.n_azimuth))
    for n in range(n_steps + 1):
        rotor_aero_step(n * DT, OMEGA, pitch_of_t(n * DT), n > 0, rotor)
        thrust[n] = rotor.work.hub[0]
        if inflow.model == "dynamic":  # the filter's newest axial induced velocity
            induced[n] = rotor.inflow.w[1 - int(rotor.inflow.clock[1]), :, :, 0]
        else:
            induced[n] = rotor.memory.sectors[:, :, bemt.OUT_U]
    return thrust, induced, rotor


def test_pitch_step_at_constant_speed_follows_the_two_filters(iea15):
    """Pitch 0 -> 2 deg at constant rotor speed and wind, constant tau1: every sector's
    axial induced velocity follows the two filters' analytic step response (the input
    steps within one time step) and the thrust overshoots the new steady value, then
    relaxes to it."""
    tau1 = 6.0
    step_at = 5 * DT
    pitch = lambda t: 0.0 if t < step_at - 1e-9 else np.deg2rad(2.0)  # noqa: E731
    n = int(10 * tau1 / DT)
    thrust, induced, rotor = _pitch_history(DynamicInflow("dynamic", tau1=tau1), iea15, pitch, n)
    qs_thrust, qs_induced, _ = _pitch_history(DynamicInflow(), iea15, pitch, n)
    k5 = 5
    u0, u1 = qs_induced[k5 - 1], qs_induced[-1]
    ratio = rotor.inflow.tau2_ratio[:, None]
    t = (np.arange(n + 1) - k5) * DT
    # the input ramps from u0 to u1 over the step k5-1 -> k5: the exact ramp response,
    # from the step response by superposition of the ramp's integral
    tau2 = ratio * tau1
    worst = 0.0
    for m in (k5 + 40, k5 + 400, k5 + 1200):
        tm = t[m] + DT  # time since the ramp started
        c1 = -(1 - OYE_K) * tau1 / (tau1 - tau2)
        c2 = -1 - c1

        def integral(tt):  # integral over [tt - DT, tt] of the unit step response / DT
            e = lambda tau: tau * (np.exp(-(tt - DT) / tau) - np.exp(-tt / tau)) / DT  # noqa: E731
            return 1.0 + c1 * e(tau1) + c2 * e(tau2)
        want = u0 + (u1 - u0) * integral(tm)
        worst = max(worst, float(np.max(np.abs(induced[m] - want))))
    assert worst < 1e-6 * float(np.max(np.abs(u1)))
    # thrust: steady at both ends, an overshoot in the direction of the change between
    assert thrust[k5 - 1] == pytest.approx(qs_thrust[k5 - 1], rel=1e-12)
    assert thrust[-1] == pytest.approx(qs_thrust[-1], rel=2e-4)
    change = qs_thrust[-1] - qs_thrust[k5 - 1]
    assert change < 0  # feathering unloads the rotor
    assert (thrust[k5] - qs_thrust[-1]) / change > 0.3
    # late in the relaxation only the slow filter is left: the deviation decays like e^(-t/tau1)
    dev = np.abs(thrust - qs_thrust[-1])
    i1, i2 = k5 + int(3 * tau1 / DT), k5 + int(5 * tau1 / DT)
    rate = math.log(dev[i1] / dev[i2]) / ((i2 - i1) * DT)
    assert rate == pytest.approx(1.0 / tau1, rel=0.05)


def test_steady_conditions_give_exactly_the_quasi_steady_loads(iea15):
    pitch = lambda t: np.deg2rad(1.0)  # noqa: E731
    dyn, _, _ = _pitch_history(DynamicInflow("dynamic"), iea15, pitch, 200)
    qs, _, _ = _pitch_history(DynamicInflow(), iea15, pitch, 200)
    # the quasi-steady solve itself scatters by ~5e-12 from step to step (its warm secant
    # stops within 1e-9 rad of the root); the filter passes a constant input unchanged
    assert np.max(np.abs(dyn / qs - 1.0)) < 1e-10


def test_zero_time_constant_is_the_quasi_steady_rotor(iea15):
    pitch = lambda t: np.deg2rad(2.0 * math.sin(0.5 * t))  # noqa: E731
    dyn, _, _ = _pitch_history(DynamicInflow("dynamic", tau1=0.0), iea15, pitch, 400)
    qs, _, _ = _pitch_history(DynamicInflow(), iea15, pitch, 400)
    # the loads are recomputed from the induced velocities, whose inflow angle agrees
    # with the solver's root to its tolerance (1e-9 rad): loads to ~1e-10
    assert np.max(np.abs(dyn / qs - 1.0)) < 1e-8


def test_tau1_follows_the_disk_induction_and_inflow(iea15):
    """DBEMT_Mod 2: tau1 = 1.1 R / (U0 (1 - 1.3 a_bar)) from the sectors' quasi-steady
    solution, R the largest distance of a station from the shaft axis; a step uses the
    tau1 of its start."""
    disk, rotor = _rotor(DynamicInflow("dynamic"), iea15)
    rotor_aero_step(0.0, OMEGA, 0.0, False, rotor)
    a_bar = float(np.mean(rotor.memory.sectors[:, :, bemt.OUT_A]))
    u0 = float(np.mean(np.sum(rotor.work.wind_shaft * disk.e_n, axis=2)))  # inflow normal to the disk
    r = float(np.max(disk.axis_distance))
    assert 0.2 < a_bar < 0.4
    assert u0 == pytest.approx(WIND * math.cos(iea15.rotor.shaft_tilt) * math.cos(iea15.rotor.cone_angle), rel=0.01)
    assert rotor.inflow.clock[5] == pytest.approx(1.1 * r / (u0 * (1 - 1.3 * a_bar)), rel=1e-12)


def test_bad_inflow_options_are_refused():
    from fowtsim.errors import ModelError

    with pytest.raises(ModelError, match="inflow model"):
        DynamicInflow("dynamc")
    with pytest.raises(ModelError, match="tau1"):
        DynamicInflow("dynamic", tau1=-1.0)
