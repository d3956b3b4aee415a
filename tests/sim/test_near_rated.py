"""The modified strategy near rated (issue 10): the hub velocity carried through the
relative-wind schedule across its kink at rated, against its linearised form.

Kinds: analytical (the linearised gains against the operating points' derivatives, the
aerodynamic damping of imposed pitch against Eq. 28), paper (Figs. 19-21: the modified
strategy stable in regular waves at 11 m/s, where the literal form falls into a limit
cycle)."""

from __future__ import annotations

import numpy as np
import pytest

from fowtsim.cases.control_study import control_schedule
from fowtsim.control.schedule import ControlError
from fowtsim.control.strategies import PaperController, strategy
from fowtsim.io.platforms import paper_table1_mass
from fowtsim.post.damping import harmonic_damping
from fowtsim.sim.floating import FloatingTurbine, harmonic_motion, imposed_motion
from fowtsim.sim.platform import PlatformModel
from fowtsim.waves.realisation import WaveRealisation
from fowtsim.wind.field import steady_field


@pytest.fixture(scope="module")
def coarse(iea15):
    return control_schedule(iea15, n_radial=20, n_azimuth=12)


def test_linearised_gain_is_eq29_less_the_schedule_slope(coarse):
    """Above rated (dOmega/dV = 0) Eq. (29) is dbeta/dV + (dF/dV)/(dF/dbeta): the
    thrust-neutral gain is what is left once the schedule's own answer is taken off, and it
    stays finite where Eq. (29) is singular."""
    cs, schedule, _ = coarse
    vr = cs.rated_wind_speed
    pts = {p.wind_speed: p for p in schedule.table(cs.wind_speed)}
    far = (cs.wind_speed > vr + 0.5) & (cs.wind_speed < 24.0)
    for v, k_lin, k29 in zip(cs.wind_speed[far], cs.k_beta_linear[far], cs.k_beta_eq29[far]):
        assert k_lin == pytest.approx(k29 - pts[v].dbeta_dv, rel=1e-9, abs=1e-12), v
    near = (cs.wind_speed > vr) & (cs.wind_speed < vr + 0.5)
    assert np.abs(cs.k_beta_eq29[near]).max() > 5 * np.abs(cs.k_beta_linear[near]).max()
    assert np.all(np.rad2deg(np.abs(cs.k_beta_linear[cs.above_rated])) < 2.5)
    # the torque gain balances the aerodynamic torque (Eq. 30 = 0) at fixed speed
    for v, k_tau, k_lin in zip(cs.wind_speed[far], cs.k_tau_linear[far], cs.k_beta_linear[far]):
        p = pts[v]
        assert -p.dtau_dv + k_lin * p.dtau_dbeta == pytest.approx(k_tau, rel=1e-9)


def test_the_linearised_form_needs_the_scheduled_k_beta():
    with pytest.raises(ControlError, match="feedback_form"):
        strategy("const_kbeta", feedback_form="linearised")
    with pytest.raises(ControlError, match="feedback_form"):
        strategy("modified", feedback_form="tangent")


@pytest.mark.parametrize("wind_speed", [10.8, 11.0, 12.0])
def test_imposed_pitch_near_rated_has_no_negative_aerodynamic_damping(iea15, coarse, wind_speed):
    """Imposed platform pitch at its natural frequency (1 deg, 0.036 Hz about a point near
    the CoM: the paper's Fig. 14b, hub velocity about 0.5 m/s): the linearised form keeps
    C_aero about zero at 12 m/s and small but positive near rated; the literal form (the
    schedule at the relative wind, the bounded Eq. 29) gives strongly negative damping
    within 0.6 m/s of rated, more negative than the rotor's own damping is positive."""
    cs, schedule, disk = coarse
    dt, f = 0.1, 0.036
    q, v = harmonic_motion("pitch", np.deg2rad(1.0), f, int(round(8 / f / dt)), dt, about_height=-10.0)
    op = schedule.operating_point(wind_speed)
    natural = op.dthrust_dv  # the rotor's own damping at fixed speed and pitch
    wind = steady_field(wind_speed, iea15.rotor.hub_height)
    damping = {}
    for form in ("linearised", "schedule"):
        controller = PaperController(iea15, cs, strategy("modified", feedback_form=form), dt)
        ds = imposed_motion(iea15, disk, wind, controller, q, v, dt, op.rotor_speed, op.pitch, op.generator_torque)
        damping[form], _ = harmonic_damping(ds.time.values, ds.RotFxi.values * 1e3, ds.HubTVxi.values, f,
                                            start=2 / f)
    if wind_speed > 11.5:
        assert abs(damping["linearised"]) < 0.1 * natural
    else:
        assert 0.0 < damping["linearised"] < 0.3 * natural
        assert damping["schedule"] < -0.5 * natural


def test_modified_strategy_is_stable_in_regular_waves_at_11mps(iea15, volturn, coarse):
    """Figs. 19-21 at 11 m/s (steady wind, H 5 m, T 10 s): the paper's modified strategy is
    stable there. The literal relative-wind form falls into a limit cycle at the platform's
    pitch period (the schedule crosses rated every cycle, the pitch sits on its stop)."""
    cs, schedule, disk = coarse
    dt = 0.1
    model = PlatformModel.build(volturn, WaveRealisation.regular(5.0, 10.0, depth=volturn.water_depth), dt=dt,
                                duration=600.0, mass=paper_table1_mass(volturn), wave_ramp=100.0)
    wind = steady_field(11.0, iea15.rotor.hub_height, 0.0)
    op = schedule.operating_point(11.0)
    std = {}
    for form in ("linearised", "schedule"):
        controller = PaperController(iea15, cs, strategy("modified", feedback_form=form), dt)
        ds = FloatingTurbine(iea15, model, disk, wind, controller, thrust_ramp=100.0).run(
            op.rotor_speed, op.pitch, op.generator_torque)
        late = ds.sel(time=slice(350, None))
        std[form] = (float(late.PtfmPitch.std()), float(late.RotSpeed.std()), float(late.RotSpeed.max()))
    pitch, rotor, rotor_max = std["linearised"]
    assert pitch < 0.6 and rotor < 0.1 and rotor_max < 7.56 * 1.05
    assert std["schedule"][0] > 2 * pitch
