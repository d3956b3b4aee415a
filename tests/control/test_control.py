"""Controller schedule and the bottom-fixed turbine in steady wind: the gains give the
designed closed-loop poles of the linear rotor model (analytical), k_beta of Eq. (29)
cancels the closed-loop aerodynamic damping (analytical), the closed loop settles to the
steady schedule (paper Section 4.1.1) and never exceeds the actuator limits; bad
parameters are rejected."""

from __future__ import annotations

import numpy as np
import pytest

from fowtsim.aero.operating_points import OperatingSchedule
from fowtsim.aero.rotor import RotorDisk
from fowtsim.aero.steady import SteadyRotor
from fowtsim.control.interface import Measurements
from fowtsim.control.schedule import CONSTANT_K_BETA, ControlError, ControlSchedule
from fowtsim.control.strategies import PaperController, strategy
from fowtsim.model.rotor import ModelError
from fowtsim.model.turbine import OperatingLimits
from fowtsim.sim.fixed import FixedTurbine
from fowtsim.wind.field import steady_field


def assert_within_limits(ds, limits, dt, pitch_rate=None):
    """Pitch range and rate, torque range and slew of a run never exceeded."""
    pitch = np.deg2rad(ds.BldPitch1.values)
    torque = ds.GenTq.values * 1e3
    rate = limits.max_pitch_rate if pitch_rate is None else pitch_rate
    assert pitch.min() >= limits.min_pitch - 1e-12 and pitch.max() <= limits.max_pitch + 1e-12
    assert np.abs(np.diff(pitch)).max() <= rate * dt * (1 + 1e-9)
    assert torque.max() <= limits.rated_generator_torque * (1 + 1e-9) and torque.min() >= 0
    assert np.abs(np.diff(torque)).max() <= limits.max_torque_rate * dt * (1 + 1e-9)


@pytest.fixture(scope="module")
def setup(iea15):
    disk = RotorDisk.from_rotor(iea15.rotor, 50, 36)
    schedule = OperatingSchedule(iea15, SteadyRotor(disk))
    points = schedule.table(np.arange(3.0, 25.01, 0.5))
    return disk, schedule, points, ControlSchedule.from_points(iea15, points, schedule.rated_wind_speed)


def test_bounded_k_beta_reaches_eq29_just_above_rated(iea15):
    """The default schedule (fine table near rated): k_beta rises from 0 at rated without a
    jump, stays below the paper's constant k_beta, and cancels the aerodynamic damping
    (Eq. 28) from 0.4 m/s above rated on, where turbulence keeps the operating point."""
    from fowtsim.cases.control_study import control_schedule

    cs, schedule, _ = control_schedule(iea15, 20, 12)
    points = schedule.table(cs.wind_speed)
    v, vr = cs.wind_speed, cs.rated_wind_speed
    assert np.all(cs.k_beta <= CONSTANT_K_BETA + 1e-12) and np.all(cs.k_beta >= 0)
    assert np.all(cs.k_beta[v <= vr] == 0.0)
    # no jump: the rise from 0 to the bound spreads over at least a few 0.05 m/s steps
    assert np.max(np.abs(np.diff(cs.k_beta))) < 0.5 * CONSTANT_K_BETA
    for p, kb in zip(points, cs.k_beta):
        if p.wind_speed >= vr + 0.4:
            c_aero = p.dthrust_dv_closed_loop - kb * p.dthrust_dbeta
            assert abs(c_aero) < 0.1 * abs(p.dthrust_dv_closed_loop), p.wind_speed


def test_gains_place_the_designed_poles(iea15, setup):
    _, _, points, cs = setup
    inertia = iea15.rotor_inertia
    w_b, z_b = cs.pitch_tuning
    w_t, z_t = cs.torque_tuning
    for p, kp_b, ki_b, kp_t, ki_t, above in zip(points, cs.pitch_kp, cs.pitch_ki, cs.torque_kp,
                                                cs.torque_ki, cs.above_rated):
        a = p.dtau_domega / inertia
        if above and p.wind_speed >= cs.rated_wind_speed + 2.0:
            b = p.dtau_dbeta / inertia
            # Eq. (15): s^2 - (A + B kp) s - B ki = s^2 + 2 zeta w s + w^2
            assert -(a + b * kp_b) == pytest.approx(2 * z_b * w_b, rel=1e-9)
            assert -b * ki_b == pytest.approx(w_b**2, rel=1e-9)
        elif not above:
            b = -1.0 / inertia
            assert -(a + b * kp_t) == pytest.approx(2 * z_t * w_t, rel=1e-9)
            assert -b * ki_t == pytest.approx(w_t**2, rel=1e-9)


def test_k_beta_cancels_the_closed_loop_aerodynamic_damping(setup):
    _, _, points, cs = setup
    for p, kb, above in zip(points, cs.k_beta_eq29, cs.above_rated):
        c_aero = p.dthrust_dv_closed_loop - kb * p.dthrust_dbeta  # Eq. (28)
        if above:
            assert p.dthrust_dv_closed_loop < 0 and kb > 0  # negative damping, positive gain
            assert c_aero == pytest.approx(0.0, abs=1e-6 * abs(p.dthrust_dv_closed_loop))
        else:
            assert kb == 0.0 and c_aero > 0  # below rated the thrust damps by itself
    # away from the transition the smoothed gain is Eq. (29) itself, and it is continuous
    far = cs.wind_speed > cs.rated_wind_speed + 3.0
    np.testing.assert_allclose(cs.k_beta[far], cs.k_beta_eq29[far])
    assert np.max(np.abs(np.diff(cs.k_beta))) < 0.5 * np.max(np.abs(cs.k_beta_eq29))


@pytest.mark.parametrize("wind", [5.0, 8.0, 10.59, 12.0, 16.0, 20.0, 25.0])
def test_closed_loop_settles_to_the_schedule(iea15, setup, wind):
    disk, schedule, _, cs = setup
    op = schedule.operating_point(wind)
    dt = 0.1
    turbine = FixedTurbine(iea15, disk, steady_field(wind, iea15.rotor.hub_height, 0.0, duration=1.0),
                           PaperController(iea15, cs, strategy("baseline"), dt), dt, "hub")
    ds = turbine.run(600.0, 0.97 * op.rotor_speed, op.pitch, op.generator_torque)
    end = ds.sel(time=slice(580.0, None)).mean()
    assert float(end.RotSpeed) == pytest.approx(op.rotor_speed * 30 / np.pi, rel=0.005)
    assert float(end.GenPwr) == pytest.approx(op.electrical_power / 1e3, rel=0.01)
    assert float(end.BldPitch1) == pytest.approx(np.rad2deg(op.pitch), abs=0.2)
    assert_within_limits(ds, iea15.limits, dt)


@pytest.mark.parametrize("washout", [0.0, 0.2])
def test_hub_velocity_washout_is_a_first_order_high_pass_on_the_feedback(iea15, setup, washout):
    """A step of the hub velocity reaches the pitch through k_beta_linear (the low-pass made
    transparent): held without the washout (the paper's controller), decaying as
    exp(-w t) with it; the operating point and the PI loop do not see it."""
    _, _, _, cs = setup
    dt, wind, step = 0.05, 16.0, 0.01
    omega_ref = float(np.interp(wind, cs.wind_speed, cs.rotor_speed))
    k_beta = float(np.interp(wind, cs.wind_speed, cs.k_beta_linear))
    controller = PaperController(iea15, cs, strategy("modified", hub_velocity_filter=1e3,
                                                     hub_velocity_washout=washout), dt)
    pitch = float(np.interp(wind, cs.wind_speed, cs.pitch))
    torque = float(np.interp(wind, cs.wind_speed, cs.generator_torque))
    answer = []
    for n in range(400):
        cmd = controller.step(Measurements(n * dt, omega_ref, omega_ref * iea15.drivetrain.gearbox_ratio, pitch,
                                           torque, wind_signal=wind, hub_velocity=step if n > 0 else 0.0))
        pitch, torque = cmd.pitch[0], cmd.torque
        answer.append(pitch)
    n = np.arange(1, 400)
    assert k_beta < 0  # the thrust-neutral gain above rated: pitch to feather as the hub moves upwind
    np.testing.assert_allclose(np.array(answer[1:]) - answer[0], k_beta * step * np.exp(-washout * n * dt),
                               rtol=1e-6)


@pytest.mark.parametrize("kp_min", [None, 0.0])
def test_pitch_kp_min_bounds_the_proportional_answer(iea15, setup, kp_min):
    """At 20 m/s Eq. (16) with omega_des 0.04 rad/s gives a negative proportional gain (the
    rotor's own speed damping exceeds 2 zeta omega_des); ``pitch_kp_min`` 0 removes it: the
    first step's answer to a speed error is then the integral's alone."""
    _, _, points, cs = setup
    wind, err, dt = 20.0, 0.002, 0.05  # rad/s: an answer within one step of the pitch rate limit
    p = min(points, key=lambda q: abs(q.wind_speed - wind))
    assert p.wind_speed == wind
    a = p.dtau_domega / iea15.rotor_inertia
    assert -a > 2 * cs.pitch_tuning[1] * cs.pitch_tuning[0]  # the sign change's condition, Eq. (16)
    kp = float(np.interp(wind, cs.wind_speed, cs.pitch_kp))
    ki = float(np.interp(wind, cs.wind_speed, cs.pitch_ki))
    assert kp < 0
    omega_ref = float(np.interp(wind, cs.wind_speed, cs.rotor_speed))
    pitch = float(np.interp(wind, cs.wind_speed, cs.pitch))
    controller = PaperController(iea15, cs, strategy("modified", pitch_kp_min=kp_min), dt)
    cmd = controller.step(Measurements(0.0, omega_ref + err, omega_ref + err, pitch,
                                       float(np.interp(wind, cs.wind_speed, cs.generator_torque)),
                                       wind_signal=wind))
    expected = (kp if kp_min is None else max(kp, kp_min)) * err + ki * err * dt
    assert cmd.pitch[0] - pitch == pytest.approx(expected, rel=1e-6, abs=1e-12)


def test_modified_strategy_with_an_infinite_washout_is_the_detuned_controller(iea15, setup):
    """The linearised modified strategy is the detuned controller of the same gains (inflow
    operating point, omega_des 0.04) plus its hub-velocity feedback: with a washout that
    lets no hub velocity through, the two command the same pitch and torque to the bit
    (docs/paper-comparison-notes.md, "The feedback's frequency shaping")."""
    _, _, _, cs = setup
    dt = 0.05
    rng = np.random.default_rng(7)
    modified = PaperController(iea15, cs, strategy("modified", hub_velocity_washout=1e9), dt)
    detuned = PaperController(iea15, cs, strategy("detuned", pitch_omega=0.04), dt)
    plain = PaperController(iea15, cs, strategy("modified"), dt)
    state = {c: (0.0, float(cs.generator_torque[0])) for c in (modified, detuned, plain)}
    differs = 0
    for n in range(2000):
        wind = 11.0 + 1.5 * np.sin(0.02 * n) + 0.5 * rng.standard_normal()
        omega = 0.79 + 0.02 * rng.standard_normal()
        m = dict(time=n * dt, rotor_speed=omega, generator_speed=omega, wind_signal=wind,
                 hub_velocity=0.8 * np.sin(0.011 * n) + 0.2 * rng.standard_normal())
        out = {}
        for c in state:
            pitch, torque = state[c]
            cmd = c.step(Measurements(pitch=pitch, torque=torque, **m))
            state[c] = out[c] = (cmd.pitch[0], cmd.torque)
        assert out[modified] == out[detuned], n
        differs += out[plain] != out[detuned]
    assert differs > 1500  # the feedback acts (alike: both commands on a rate or range limit)


def test_bad_controller_parameters(iea15, setup):
    _, _, points, cs = setup
    with pytest.raises(ControlError, match="pitch_omega must be positive"):
        strategy("baseline", pitch_omega=-0.04)
    with pytest.raises(ControlError, match="unknown control strategy"):
        strategy("fuzzy")
    with pytest.raises(ControlError, match="omega_des must be positive"):
        ControlSchedule.from_points(iea15, points, cs.rated_wind_speed, pitch_tuning=(-0.1, 1.0))
    lim = iea15.limits
    with pytest.raises(ModelError, match="min_pitch .* must be below max_pitch"):
        OperatingLimits(**{**lim.__dict__, "min_pitch": lim.max_pitch, "max_pitch": lim.min_pitch})
    with pytest.raises(ControlError, match="control time step"):
        PaperController(iea15, cs, strategy("baseline"), 0.0)


def test_rotor_average_wind_control_fluctuates_less_than_hub_wind_control(iea15, setup):
    """The paper's Figs. 10-11 claim at 15 m/s, TI 10 %, one seed for both runs."""
    from fowtsim.wind.turbulence import TurbulenceSpec, generate_turbulence

    disk, schedule, _, cs = setup
    dt = 0.1
    field = generate_turbulence(TurbulenceSpec(mean_speed=15.0, duration=300.0, dt=dt,
                                               turbulence_intensity=0.10, seed=1))
    op = schedule.operating_point(15.0)
    stats = {}
    for signal in ("hub", "rotor_average"):
        turbine = FixedTurbine(iea15, disk, field, PaperController(iea15, cs, strategy("baseline"), dt), dt, signal)
        ds = turbine.run(300.0, op.rotor_speed, op.pitch, op.generator_torque).sel(time=slice(50.0, None))
        stats[signal] = (float(ds.RotSpeed.std()), float(ds.RtFldFxh.std()))
        assert_within_limits(ds, iea15.limits, dt)
    assert stats["rotor_average"][0] < stats["hub"][0]
    assert stats["rotor_average"][1] < stats["hub"][1]


def test_rosco_in_the_loop_holds_rated_speed_at_12_mps(iea15, setup):
    from fowtsim.control.rosco_bridge import RoscoController
    from fowtsim.io.turbines import umaine_semi_dir

    disk, schedule, _, _ = setup
    op = schedule.operating_point(12.0)
    dt = 0.05
    rosco = RoscoController(umaine_semi_dir() / "IEA-15-240-RWT-UMaineSemi_DISCON.IN", dt,
                            iea15.drivetrain.gearbox_ratio, iea15.drivetrain.generator_efficiency)
    try:
        turbine = FixedTurbine(iea15, disk, steady_field(12.0, iea15.rotor.hub_height, 0.0, duration=1.0),
                               rosco, dt, "hub")
        ds = turbine.run(150.0, 0.95 * op.rotor_speed, 0.5 * op.pitch, op.generator_torque)
    finally:
        rosco.close()
    assert ds.attrs["strategy"] == "rosco"
    # ROSCO keeps to the DISCON.IN limits the turbine's were read from
    lim = iea15.limits
    pitch = np.deg2rad(ds.BldPitch1.values)
    torque = ds.GenTq.values * 1e3
    assert np.abs(np.diff(pitch)).max() <= lim.max_pitch_rate * dt * (1 + 1e-4)
    assert lim.min_pitch - 1e-6 <= pitch.min() and pitch.max() <= lim.max_pitch
    assert torque.max() <= lim.max_generator_torque * (1 + 1e-6)
    # (ROSCO's first command after its initialisation is not slew-limited against the
    # torque it was initialised with; from then on it is)
    assert np.abs(np.diff(torque)[1:]).max() <= lim.max_torque_rate * dt * (1 + 1e-4)
    end = ds.sel(time=slice(100.0, None))
    assert float(end.RotSpeed.mean()) == pytest.approx(iea15.limits.rated_rotor_speed * 30 / np.pi, rel=0.02)
    assert float(end.GenPwr.mean()) == pytest.approx(15000.0, rel=0.02)


def test_several_rosco_controllers_live_in_one_process(iea15):
    """ROSCO refuses a second initialisation of a loaded library; each controller loads
    its own copy, so a sweep can run ROSCO case after case (and side by side)."""
    from fowtsim.control.rosco_bridge import RoscoController
    from fowtsim.io.turbines import umaine_semi_dir

    discon = umaine_semi_dir() / "IEA-15-240-RWT-UMaineSemi_DISCON.IN"
    first = RoscoController(discon, 0.05)
    second = RoscoController(discon, 0.05)
    try:
        for c in (first, second):
            c.reset(Measurements(0.0, 0.79, 0.79, 0.1, 1.9e7))
            command = c.step(Measurements(0.05, 0.79, 0.79, 0.1, 1.9e7, wind_signal=12.0))
            assert 0.0 <= command.collective_pitch < 0.5 and 1.0e7 < command.torque < 2.5e7
    finally:
        first.close()
        second.close()
    third = RoscoController(discon, 0.05)
    third.reset(Measurements(0.0, 0.79, 0.79, 0.1, 1.9e7))
    third.close()


def test_missing_discon_is_a_clear_error(tmp_path):
    from fowtsim.control.rosco_bridge import RoscoController

    with pytest.raises(ControlError, match="DISCON.IN not found"):
        RoscoController(tmp_path / "nope" / "DISCON.IN", 0.05)


class _HoldSchedule:
    """A user controller: the steady schedule's pitch and torque, no feedback."""

    def __init__(self, pitch, torque):
        self.pitch, self.torque, self.calls = pitch, torque, 0

    def reset(self, time, rotor_speed, pitch, torque):
        self.calls = 0

    def step(self, time, rotor_speed, wind_speed, hub_velocity=0.0, pitch=None, torque=None):
        self.calls += 1
        self.measured = (pitch, torque)
        return self.pitch, self.torque


def test_a_user_controller_runs_through_the_same_interface(iea15, setup):
    disk, schedule, _, _ = setup
    op = schedule.operating_point(16.0)
    user = _HoldSchedule(op.pitch, op.generator_torque)
    turbine = FixedTurbine(iea15, disk, steady_field(16.0, iea15.rotor.hub_height, 0.0, duration=1.0), user,
                           0.1, "hub")
    ds = turbine.run(30.0, op.rotor_speed, op.pitch, op.generator_torque)
    assert user.calls == 301 and user.measured == (op.pitch, op.generator_torque)
    # open loop at the schedule's own equilibrium: the rotor stays there
    assert float(ds.RotSpeed[-1]) == pytest.approx(op.rotor_speed * 30 / np.pi, rel=1e-3)


def test_pitch_loop_rotor_speed_response_has_the_designed_dynamics(iea15, setup):
    """Above rated, a rotor-speed disturbance decays as the designed critically damped
    second-order system (Eq. 15): with zeta = 1 the error crosses zero at t = 1/omega and
    has its extreme, -e0 exp(-2), at t = 2/omega. The operating point is frozen (the
    filtered wind equals the steady wind), so the PI loop alone acts."""
    disk, schedule, _, cs = setup
    wind = 16.0
    op = schedule.operating_point(wind)
    dt = 0.1
    w_des = cs.pitch_tuning[0]
    turbine = FixedTurbine(iea15, disk, steady_field(wind, iea15.rotor.hub_height, 0.0, duration=1.0),
                           PaperController(iea15, cs, strategy("baseline", max_pitch_rate=np.deg2rad(8.0)), dt),
                           dt, "hub")
    e0 = 0.01 * op.rotor_speed
    ds = turbine.run(160.0, op.rotor_speed + e0, op.pitch, op.generator_torque)
    assert_within_limits(ds, iea15.limits, dt, np.deg2rad(8.0))
    err = ds.RotSpeed.values * np.pi / 30 - op.rotor_speed
    t = ds.time.values
    crossing = t[np.nonzero(np.diff(np.sign(err)) != 0)[0][0]]
    k = int(np.argmin(err))
    assert crossing == pytest.approx(1.0 / w_des, rel=0.15)
    assert t[k] == pytest.approx(2.0 / w_des, rel=0.15)
    assert err[k] == pytest.approx(-e0 * np.exp(-2.0), rel=0.15)


def test_wind_step_response_has_the_designed_dynamics(iea15, setup):
    """A small wind step above rated (16 -> 16.4 m/s): the scheduled feed-forward follows
    the filtered wind, leaving the PI loop a short pulse B_V (V - V_f); the rotor-speed
    error then follows the designed critically damped response, crossing zero near
    t = 1/omega_des after the step and reaching its extreme near 2/omega_des."""
    from fowtsim.wind.field import WindField

    disk, schedule, _, cs = setup
    dt, t_step, v0, v1 = 0.1, 10.0, 16.0, 16.4
    t = np.arange(0.0, 200.0 + dt / 2, dt)
    y = np.linspace(-130, 130, 5)
    z = np.linspace(20, 280, 5)
    u = np.zeros((t.size, z.size, y.size, 3), np.float32)
    u[..., 0] = np.where(t >= t_step, v1, v0)[:, None, None]
    field = WindField(y=y, z=z, dt=dt, u=u, propagation_speed=v0)
    op = schedule.operating_point(v0)
    turbine = FixedTurbine(iea15, disk, field,
                           PaperController(iea15, cs, strategy("baseline", max_pitch_rate=np.deg2rad(8.0)), dt),
                           dt, "hub")
    ds = turbine.run(200.0, op.rotor_speed, op.pitch, op.generator_torque)
    assert_within_limits(ds, iea15.limits, dt, np.deg2rad(8.0))
    err = ds.RotSpeed.values * np.pi / 30 - op.rotor_speed
    after = t > t_step + 1.0
    w_des = cs.pitch_tuning[0]
    k_peak = int(np.argmax(np.where(after, err, -np.inf)))
    assert err[k_peak] > 0  # the gust first speeds the rotor up
    crossing = t[after][np.nonzero(np.diff(np.sign(err[after])) != 0)[0][0]] - t_step
    k_min = int(np.argmin(np.where(after, err, np.inf)))
    assert crossing == pytest.approx(1.0 / w_des, rel=0.15)
    assert t[k_min] - t_step == pytest.approx(2.0 / w_des, rel=0.15)


def test_a_non_finite_command_stops_the_bottom_fixed_run_at_its_step(iea15, setup):
    """A schedule poisoned with NaN after it was built: the compiled bottom-fixed loop stops
    at the step the controller first commands NaN, saying so (issue 16), with the series up
    to it kept, instead of a 'run away' one step later."""
    from fowtsim.control.controller import R_PITCH
    from fowtsim.sim.platform import SimulationUnstable

    disk, schedule, _, cs = setup
    op = schedule.operating_point(12.0)
    dt = 0.1
    controller = PaperController(iea15, cs, strategy("baseline"), dt)
    controller.packed().table[R_PITCH, :] = np.nan
    turbine = FixedTurbine(iea15, disk, steady_field(12.0, iea15.rotor.hub_height, 0.0, duration=1.0),
                           controller, dt, "hub")
    with pytest.raises(SimulationUnstable,
                       match=r"^the controller commanded a non-finite blade pitch or generator torque at t = 0.00 s"
                       ) as raised:
        turbine.run(20.0, op.rotor_speed, op.pitch, op.generator_torque)
    partial = raised.value.partial
    assert partial.time.size == 1 and np.isfinite(partial.RotSpeed.values).all()


def test_steady_points_are_made_once_per_turbine_and_disk(monkeypatch, tmp_path):
    """A second schedule of a turbine of the same content and disk makes no steady solve and
    gives the same numbers to the last bit, also for the operating point solved after it
    (the steady solver's warm start is carried); another turbine or another disk solves."""
    import dataclasses
    from collections import OrderedDict

    from fowtsim.cases import control_study
    from fowtsim.cases.control_study import control_schedule
    from fowtsim.io.turbines import load_turbine

    monkeypatch.setattr(control_study, "_STEADY_POINTS", OrderedDict())
    monkeypatch.setenv("FOWTSIM_CACHE_DIR", str(tmp_path))  # an empty disk cache: nothing kept from before
    solves = []
    original = SteadyRotor.loads
    monkeypatch.setattr(SteadyRotor, "loads", lambda self, *a: solves.append(1) or original(self, *a))

    first_cs, first, _ = control_schedule(load_turbine("IEA-15-240-RWT"), 12, 8)
    assert len(solves) > 100  # made here
    made = len(solves)
    again_cs, again, _ = control_schedule(load_turbine("IEA-15-240-RWT"), 12, 8)
    assert len(solves) == made  # a turbine loaded again, the same content: kept
    for name in ("wind_speed", "pitch", "pitch_kp", "torque_kp", "k_beta", "k_tau"):
        assert np.array_equal(getattr(again_cs, name), getattr(first_cs, name)), name
    assert again.rated_wind_speed == first.rated_wind_speed
    assert again.operating_point(13.3) == first.operating_point(13.3)

    before = len(solves)
    base = load_turbine("IEA-15-240-RWT")
    changed = dataclasses.replace(base, limits=dataclasses.replace(base.limits,
                                                                   rated_generator_torque=0.9 * base.limits.rated_generator_torque))
    control_schedule(changed, 12, 8)
    assert len(solves) > before + 100
    before = len(solves)
    control_schedule(base, 12, 6)
    assert len(solves) > before + 100


def test_steady_points_kept_on_disk_for_other_processes(monkeypatch, tmp_path):
    """A process that finds a schedule on disk (same turbine, disk and code) makes no steady
    solve and gets the same numbers to the last bit as the process that made it, also for
    an operating point solved after it; a file that is not whole is made again with the
    same numbers; other code (another source hash) never reads it; with
    FOWTSIM_SCHEDULE_CACHE=off nothing is written."""
    from collections import OrderedDict

    from fowtsim.cases import control_study
    from fowtsim.cases.control_study import control_schedule
    from fowtsim.io.turbines import load_turbine

    monkeypatch.setenv("FOWTSIM_CACHE_DIR", str(tmp_path))
    solves = []
    original = SteadyRotor.loads
    monkeypatch.setattr(SteadyRotor, "loads", lambda self, *a: solves.append(1) or original(self, *a))
    names = ("wind_speed", "rotor_speed", "pitch", "generator_torque", "pitch_kp", "pitch_ki", "k_beta", "k_tau",
             "k_beta_linear", "k_tau_linear")

    def new_process():
        monkeypatch.setattr(control_study, "_STEADY_POINTS", OrderedDict())
        made = len(solves)
        cs, schedule, _ = control_schedule(load_turbine("IEA-15-240-RWT"), 12, 8)
        return cs, schedule, len(solves) - made

    first_cs, first, made = new_process()
    assert made > 100
    files = list((tmp_path / "schedule").glob("*.npz"))
    assert len(files) == 1
    after_first = first.operating_point(13.3)

    again_cs, again, made = new_process()
    assert made == 0
    for name in names:
        assert np.array_equal(getattr(again_cs, name), getattr(first_cs, name)), name
    assert again.rated_wind_speed == first.rated_wind_speed
    assert again.operating_point(13.3) == after_first

    files[0].write_bytes(files[0].read_bytes()[:1000])  # cut short, as by a full disk
    remade_cs, remade, made = new_process()
    assert made > 100
    for name in names:
        assert np.array_equal(getattr(remade_cs, name), getattr(first_cs, name)), name
    assert remade.operating_point(13.3) == after_first

    monkeypatch.setattr(control_study, "fowtsim_source_hash", lambda: "another fowtsim")
    _, _, made = new_process()
    assert made > 100
    assert len(list((tmp_path / "schedule").glob("*.npz"))) == 2

    monkeypatch.setenv("FOWTSIM_SCHEDULE_CACHE", "off")
    for path in (tmp_path / "schedule").glob("*.npz"):
        path.unlink()
    _, _, made = new_process()
    assert made > 100
    assert not list((tmp_path / "schedule").glob("*.npz"))


def test_near_rated_gain_fit_band_from_the_case(iea15):
    """control.parameters gain_fit_low / gain_fit_high set the band of the pitch gains'
    near-rated line: with a low end of 0 the gains are Eqs. (16-17) at every point above
    rated (made here from the operating points' sensitivities); by default (2..6 m/s
    above rated) the points below rated + 2 m/s lie on the line fitted to Eqs. (16-17) over
    the band, and those from rated + 2 m/s on are Eqs. (16-17); a band the wrong way round
    is an error naming the key."""
    from fowtsim.cases.control_study import _STEADY_POINTS, _steady_points_key
    from fowtsim.cases.schema import Control, Rotor
    from fowtsim.cases.turbine_setup import turbine_schedule

    rotor = Rotor(n_radial=12, n_azimuth=8)
    unfitted, schedule, _ = turbine_schedule(
        iea15, Control(strategy="modified", parameters={"gain_fit_low": 0, "gain_fit_high": "6 m/s"}), rotor)
    fitted, _, _ = turbine_schedule(iea15, Control(strategy="modified"), rotor)
    points = _STEADY_POINTS[_steady_points_key(iea15, 12, 8, "straight", None)][0]
    v = np.array([p.wind_speed for p in points])
    a = np.array([p.dtau_domega for p in points]) / iea15.rotor_inertia
    b = np.array([p.dtau_dbeta for p in points]) / iea15.rotor_inertia
    omega, zeta = 0.04, 1.0
    above = v > schedule.rated_wind_speed + 1e-9
    kp_eq16 = -(2 * zeta * omega + a[above]) / b[above]
    ki_eq17 = -omega**2 / b[above]
    np.testing.assert_allclose(unfitted.pitch_kp[above], kp_eq16, rtol=1e-12)
    np.testing.assert_allclose(unfitted.pitch_ki[above], ki_eq17, rtol=1e-12)

    rated = schedule.rated_wind_speed
    band = above & (v >= rated + 2.0) & (v <= rated + 6.0)
    near = above & (v < rated + 2.0)
    np.testing.assert_allclose(fitted.pitch_kp[above & ~near], unfitted.pitch_kp[above & ~near], rtol=1e-12)
    line = np.polyfit(v[band], unfitted.pitch_kp[band], 1)
    np.testing.assert_allclose(fitted.pitch_kp[near], np.polyval(line, v[near]), rtol=1e-10, atol=1e-12)
    # near rated Eq. (16) is what the line replaces: far larger just above rated
    assert unfitted.pitch_kp[near][0] > 1.5 * fitted.pitch_kp[near][0]

    with pytest.raises(ValueError, match=r"gain_fit_low must be >= 0 and below gain_fit_high"):
        Control(strategy="modified", parameters={"gain_fit_low": 6.0, "gain_fit_high": 2.0})
    with pytest.raises(ValueError, match=r"parameters.gain_fit_low: expected a number in m/s"):
        Control(strategy="modified", parameters={"gain_fit_low": "2 deg"})
    # a band with fewer than two points of the schedule cannot make the line: named with the case file
    from fowtsim.io.errors import InputFileError

    with pytest.raises(InputFileError, match=r"^case.yaml: control: the pitch gains' near-rated fit band, 20 to "
                                             r"20.2 m/s above rated .* holds 0 point"):
        turbine_schedule(iea15, Control(strategy="modified", parameters={"gain_fit_low": 20, "gain_fit_high": 20.2}),
                         rotor, source="case.yaml")
