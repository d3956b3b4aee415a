"""The floating turbine: rotor kinematics on the moving platform, the rotor's loads on
the platform, the paper's negative-damping demonstration (Fig. 13) and its cure, and the
aerodynamic damping of imposed motion against the linear theory of Eq. (28).

Kinds: analytical (kinematics, load transfer against numpy), paper (behaviour of
Section 4.2.1 and Eq. 28)."""

from __future__ import annotations

import numpy as np
import pytest

from fowtsim.aero.rotor import disk_loads
from fowtsim.cases.control_study import control_schedule
from fowtsim.control.schedule import CONSTANT_K_BETA
from fowtsim.control.strategies import PaperController, strategy
from fowtsim.post.damping import harmonic_damping
from fowtsim.sim.floating import FloatingTurbine, RotorOnPlatform, harmonic_motion, imposed_motion
from fowtsim.sim.platform import PlatformModel, SimulationUnstable
from fowtsim.waves.realisation import WaveRealisation
from fowtsim.wind.field import steady_field


def _rotation(roll, pitch, yaw):
    cr, sr, cp, sp, cy, sy = np.cos(roll), np.sin(roll), np.cos(pitch), np.sin(pitch), np.cos(yaw), np.sin(yaw)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


@pytest.fixture(scope="module")
def coarse(iea15):
    """A 20 x 12 disk and its schedule: the checks here do not depend on the resolution."""
    return control_schedule(iea15, 20, 12)


def test_rotor_sees_the_wind_relative_to_its_rigid_body_motion(iea15, coarse):
    _, schedule, disk = coarse
    rotor = RotorOnPlatform(iea15, disk, steady_field(13.0, iea15.rotor.hub_height, 0.14))
    q = np.array([4.0, -1.5, 0.3, np.deg2rad(1.5), np.deg2rad(4.0), np.deg2rad(-2.0)])
    v = np.array([0.8, -0.2, 0.1, np.deg2rad(0.3), np.deg2rad(1.2), np.deg2rad(-0.4)])
    op = schedule.operating_point(13.0)
    got = rotor.loads_at(q, v, op.rotor_speed, op.pitch, op.generator_torque)
    # independent: numpy kinematics, the power law at the moved points, the disk kernel
    rot_p = _rotation(*q[3:])
    shaft = rot_p @ rotor.shaft_body
    arm = rot_p @ rotor.body_points
    points = q[:3, None] + arm
    velocity = v[:3, None] + np.cross(v[3:], arm.T).T
    wind = np.zeros_like(points)
    z = np.clip(points[2], rotor.wind.z[0], rotor.wind.z[-1])
    wind[0] = 13.0 * (z / iea15.rotor.hub_height) ** 0.14
    relative = (shaft.T @ (wind - velocity)).T.reshape(disk.n_radial, disk.n_azimuth, 3)
    expected = disk_loads(disk, relative, op.rotor_speed, op.pitch)
    # the field is piecewise linear between 13 m grid rows: compare at that accuracy
    np.testing.assert_allclose(got.hub, expected, rtol=2e-3, atol=2e-3 * np.abs(expected).max())
    hub_arm = rot_p @ rotor.apex_body
    assert got.hub_velocity == pytest.approx(v[0] + np.cross(v[3:], hub_arm)[0], rel=1e-12)


def test_a_surging_rotor_is_a_fixed_rotor_in_the_relative_wind(iea15, coarse):
    _, schedule, disk = coarse
    op = schedule.operating_point(12.0)
    moving = RotorOnPlatform(iea15, disk, steady_field(14.0, iea15.rotor.hub_height))
    at_rest = RotorOnPlatform(iea15, disk, steady_field(12.0, iea15.rotor.hub_height))
    v = np.array([2.0, 0, 0, 0, 0, 0])
    a = moving.loads_at(np.zeros(6), v, op.rotor_speed, op.pitch, op.generator_torque)
    b = at_rest.loads_at(np.zeros(6), None, op.rotor_speed, op.pitch, op.generator_torque)
    np.testing.assert_allclose(a.hub, b.hub, rtol=1e-9, atol=1e-6)
    assert a.hub_wind == pytest.approx(14.0) and a.hub_velocity == pytest.approx(2.0)


def test_rotor_loads_reach_the_platform_reference_point(iea15, coarse):
    _, schedule, disk = coarse
    rotor = RotorOnPlatform(iea15, disk, steady_field(11.0, iea15.rotor.hub_height, 0.14))
    q = np.array([15.0, 2.0, -0.5, np.deg2rad(0.5), np.deg2rad(5.0), np.deg2rad(3.0)])
    op = schedule.operating_point(11.0)
    reaction = 0.97 * op.generator_torque
    got = rotor.loads_at(q, None, op.rotor_speed, op.pitch, reaction)
    shaft = _rotation(*q[3:]) @ rotor.shaft_body
    force = shaft @ got.hub[:3]
    arm = _rotation(*q[3:]) @ rotor.apex_body
    moment = shaft @ np.array([reaction, got.hub[4], got.hub[5]]) + np.cross(arm, force)
    np.testing.assert_allclose(got.platform, np.concatenate([force, moment]), rtol=1e-12, atol=1e-3)
    # thrust about 150 m up: the pitching moment is nearly thrust times hub height
    assert got.platform[4] == pytest.approx(force[0] * iea15.rotor.hub_height, rel=0.1)


@pytest.fixture(scope="module")
def still_water_12(iea15, volturn, coarse):
    """Fig. 13: still water, steady 12 m/s, the thrust ramped in over 100 s, pitch rate 8 deg/s."""
    cs, schedule, disk = coarse
    dt = 0.1
    model = PlatformModel.build(volturn, WaveRealisation.still_water(volturn.water_depth), dt=dt, duration=450.0)
    wind = steady_field(12.0, iea15.rotor.hub_height)
    op = schedule.operating_point(12.0)
    runs = {}
    for name in ("baseline", "const_kbeta", "modified"):
        controller = PaperController(iea15, cs, strategy(name, max_pitch_rate=np.deg2rad(8.0)), dt)
        sim = FloatingTurbine(iea15, model, disk, wind, controller, thrust_ramp=100.0)
        runs[name] = sim.run(op.rotor_speed, op.pitch, op.generator_torque)
    return runs


def test_baseline_control_makes_the_platform_pitch_unstable_above_rated(still_water_12):
    late = {k: ds.sel(time=slice(250, None)) for k, ds in still_water_12.items()}
    assert float(late["baseline"].PtfmPitch.std()) > 1.0  # grows into large oscillations
    for name in ("const_kbeta", "modified"):
        w = late[name]
        assert float(w.PtfmPitch.std()) < 0.2, name  # settles to a static offset
        assert float(w.RtFldFxh.std()) < 0.02 * float(w.RtFldFxh.mean()), name  # and a constant thrust
        assert float(w.RotSpeed.mean()) == pytest.approx(7.56, rel=0.02), name


def test_the_platform_settles_at_the_static_balance_of_its_rotor_loads(still_water_12, iea15, volturn, coarse):
    """The time loop (rotor loads through the external-load hook) ends where the static
    solver puts the platform under the same rotor state."""
    cs, _, disk = coarse
    ds = still_water_12["const_kbeta"].sel(time=slice(400, None))
    model = PlatformModel.build(volturn, WaveRealisation.still_water(volturn.water_depth), dt=0.1, duration=1.0)
    controller = PaperController(iea15, cs, strategy("const_kbeta"), 0.1)
    sim = FloatingTurbine(iea15, model, disk, steady_field(12.0, iea15.rotor.hub_height), controller)
    omega = float(ds.RotSpeed.mean()) * np.pi / 30
    pitch = np.deg2rad(float(ds.BldPitch1.mean()))
    q = sim.steady_pose(omega, pitch, float(ds.GenTq.mean()) * 1e3)
    assert float(ds.PtfmPitch.mean()) == pytest.approx(np.rad2deg(q[4]), abs=0.03)
    assert float(ds.PtfmHeave.mean()) == pytest.approx(q[2], abs=0.02)
    # thrust x hub height over the pitch stiffness is the right size for the offset
    assert 2.0 < np.rad2deg(q[4]) - np.rad2deg(sim.steady_pose(omega, pitch, 0.0, iterations=0)[4]) < 8.0


@pytest.mark.parametrize("wind_speed", [12.0, 16.0])
def test_imposed_surge_damping_follows_eq28(iea15, coarse, wind_speed):
    """Slow imposed surge (0.01 Hz, the quasi-steady limit of Eq. 28): the baseline's
    aerodynamic damping is dF/dV of the closed loop, negative above rated; Eq. (29)'s
    k_beta cancels it; the constant k_beta makes it positive (the paper's Fig. 14)."""
    cs, schedule, disk = coarse
    dt, f = 0.1, 0.01
    n = int(round(7 / f / dt))
    q, v = harmonic_motion("surge", 2.0, f, n, dt)
    pts = schedule.table(np.arange(3.0, 25.01, 0.5))
    vs = [p.wind_speed for p in pts]
    dfdv = np.interp(wind_speed, vs, [p.dthrust_dv_closed_loop for p in pts])
    op = schedule.operating_point(wind_speed)
    wind = steady_field(wind_speed, iea15.rotor.hub_height)
    damping = {}
    for name in ("baseline", "const_kbeta", "modified"):
        controller = PaperController(iea15, cs, strategy(name), dt)
        ds = imposed_motion(iea15, disk, wind, controller, q, v, dt, op.rotor_speed, op.pitch, op.generator_torque)
        damping[name], _ = harmonic_damping(ds.time.values, ds.RotFxi.values * 1e3, ds.HubTVxi.values, f,
                                            start=2 / f)
    assert dfdv < 0
    assert damping["baseline"] == pytest.approx(dfdv, rel=0.1)
    assert abs(damping["modified"]) < 0.1 * abs(dfdv)
    dfdb = np.interp(wind_speed, vs, [p.dthrust_dbeta for p in pts])
    assert damping["const_kbeta"] > 0.5 * (dfdv - CONSTANT_K_BETA * dfdb) > 0


def test_harmonic_motion_rotates_about_the_given_point():
    q, v = harmonic_motion("pitch", np.deg2rad(2.0), 0.05, 400, 0.1, about_height=-10.0, ramp_cycles=0.0)
    # the point 10 m below the reference point does not move
    for k in (0, 150, 333):
        r = _rotation(*q[k, 3:])
        np.testing.assert_allclose(q[k, :3] + r @ np.array([0, 0, -10.0]), [0, 0, -10.0], atol=1e-12)
    dq = np.gradient(q[:, 0], 0.1)
    np.testing.assert_allclose(v[5:-5, 0], dq[5:-5], atol=2e-3 * np.abs(v[:, 0]).max())


def test_a_non_finite_controller_command_stops_the_run_at_its_step(iea15, volturn, coarse):
    """A controller whose schedule holds NaN (here: poisoned after it was built) commands
    a NaN pitch at its first step: the run stops there, saying so (issue 16), instead of
    writing NaN loads until the platform runs away."""
    from fowtsim.control.controller import R_PITCH

    cs, schedule, disk = coarse
    dt = 0.1
    model = PlatformModel.build(volturn, WaveRealisation.still_water(volturn.water_depth), dt=dt, duration=20.0)
    op = schedule.operating_point(12.0)
    controller = PaperController(iea15, cs, strategy("modified"), dt)
    controller.packed().table[R_PITCH, :] = np.nan
    sim = FloatingTurbine(iea15, model, disk, steady_field(12.0, iea15.rotor.hub_height), controller)
    with pytest.raises(SimulationUnstable, match=r"at t = 0.100 s: the controller commanded a non-finite blade pitch"):
        sim.run(op.rotor_speed, op.pitch, op.generator_torque)
