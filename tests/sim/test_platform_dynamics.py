"""Platform time-domain behaviour: free decay against the paper's pitch frequency and a
linear eigen-analysis of the same database, regular-wave response against the
frequency-domain RAO, step-size convergence, static equilibrium."""

from __future__ import annotations

import numpy as np
import pytest

from fowtsim.hydro.frequency_domain import response_amplitude_operator
from fowtsim.hydro.hydrostatics import gravity_stiffness
from fowtsim.io.platforms import paper_table1_mass
from fowtsim.mooring.quasistatic import mooring_stiffness
from fowtsim.post.decay import decay_period_damping
from fowtsim.sim.drivers import free_decay, simulate_platform, static_equilibrium
from fowtsim.sim.platform import PlatformModel
from fowtsim.waves import WaveRealisation


def _linear_stiffness(platform, model, q_eq):
    weight = platform.mass.mass * platform.hydro.gravity
    return (platform.hydro.hydrostatic_stiffness
            + gravity_stiffness(weight, platform.mass.center_of_mass)
            + mooring_stiffness(model.lines, q_eq))


def _eigen_period(platform, model, q_eq, dof):
    """Undamped natural period of the mode dominated by ``dof``, iterating A(omega_n)."""
    h = platform.hydro
    c = _linear_stiffness(platform, model, q_eq)
    m = platform.mass.matrix()
    omega = 0.2
    for _ in range(30):
        a = np.stack([[np.interp(omega, h.omega, h.added_mass[:, i, j]) for j in range(6)]
                      for i in range(6)])
        vals, vecs = np.linalg.eig(np.linalg.solve(m + a, c))
        k = int(np.argmax(np.abs(vecs[dof]) / np.linalg.norm(vecs, axis=0)
                          * (np.abs(vals) > 1e-8)))
        omega = float(np.sqrt(vals[k].real))
    return 2 * np.pi / omega


@pytest.fixture(scope="module")
def decays(volturn):
    return {dof: free_decay(volturn, dof, amp, duration=dur, dt=0.05)[1]
            for dof, amp, dur in (("surge", 10.0, 1500.0), ("heave", 3.0, 300.0), ("pitch", 4.0, 400.0))}


def test_pitch_natural_frequency_is_the_papers(decays):
    assert decays["pitch"]["frequency_hz"] == pytest.approx(0.036, rel=0.05)


def test_decay_periods_match_the_linear_eigen_analysis(volturn, decays):
    model = PlatformModel.build(volturn, WaveRealisation.still_water(), dt=0.05, duration=1.0)
    q_eq = static_equilibrium(model)
    for dof, k in (("surge", 0), ("heave", 2), ("pitch", 4)):
        assert decays[dof]["period_s"] == pytest.approx(_eigen_period(volturn, model, q_eq, k), rel=0.03)
    # lightly damped, as a semi-submersible with member drag is
    assert 0.0 < decays["pitch"]["damping_ratio"] < 0.05


@pytest.mark.parametrize("period", [8.0, 10.0, 14.0])
def test_regular_wave_response_matches_the_rao(volturn, period):
    height = 0.5
    waves = WaveRealisation.regular(height, period, depth=volturn.water_depth)
    duration = 60 * period
    model = PlatformModel.build(volturn, waves, dt=period / 200, duration=duration, drag_model="none",
                                wave_ramp=5 * period)
    q_eq = static_equilibrium(model)
    ds = simulate_platform(model, q_eq)
    t = ds.time.values
    window = t >= duration - 30 * period
    omega = 2 * np.pi / period
    rao = response_amplitude_operator(volturn.hydro, volturn.mass.matrix(),
                                      _linear_stiffness(volturn, model, q_eq), np.array([omega]))[0]
    for k, name, scale in ((0, "PtfmSurge", 1.0), (2, "PtfmHeave", 1.0), (4, "PtfmPitch", np.rad2deg(1))):
        x = ds[name].values[window]
        amplitude = 2 * abs(np.mean((x - x.mean()) * np.exp(-1j * omega * t[window])))
        assert amplitude == pytest.approx(abs(rao[k]) * height / 2 * scale, rel=0.05), name


def test_halving_the_step_changes_pitch_statistics_by_under_one_percent(volturn):
    tp = 13.1
    dt = tp / 200
    waves = WaveRealisation.irregular_jonswap(8.5, tp, duration=600.0, dt=dt, seed=7,
                                              depth=volturn.water_depth)
    stats = []
    for step in (dt, dt / 2):
        model = PlatformModel.build(volturn, waves, dt=step, duration=600.0, wave_ramp=20.0)
        ds = simulate_platform(model)
        pitch = ds.PtfmPitch.sel(time=slice(100.0, None)).values
        stats.append((pitch.std(), np.abs(pitch - pitch.mean()).max()))
    for coarse, fine in zip(*stats):
        assert coarse == pytest.approx(fine, rel=0.01)


def test_equilibrium_is_level_with_the_papers_mass_and_pitched_by_the_rna_with_the_decks(volturn):
    table1 = volturn.replace(mass=paper_table1_mass(volturn))
    model = PlatformModel.build(table1, WaveRealisation.still_water(), dt=0.1, duration=1.0)
    q = static_equilibrium(model)
    assert abs(q[2]) < 0.05          # the pretension carries the net buoyancy
    assert abs(np.rad2deg(q[4])) < 0.05
    # deck masses: the RNA overhang puts the CoM 0.35 m upwind and the tower leans upwind
    deck = PlatformModel.build(volturn, WaveRealisation.still_water(), dt=0.1, duration=1.0)
    qd = static_equilibrium(deck)
    c = _linear_stiffness(volturn, deck, qd)
    weight = volturn.mass.mass * volturn.hydro.gravity
    assert qd[4] == pytest.approx(weight * volturn.mass.center_of_mass[0] / c[4, 4], rel=0.1)


def test_pitch_alone_decays_at_its_one_dof_period_and_held_dofs_do_not_move(volturn):
    """Only pitch free (ElastoDyn's PtfmPDOF alone): the decay's period is the 1-DOF one,
    2 pi sqrt((I55 + A55(w)) / C55), not the coupled mode's (surge-pitch coupling moves
    that by 0.9 %); the held DOFs stay where they started, to the bit."""
    model = PlatformModel.build(volturn, WaveRealisation.still_water(), dt=0.05, duration=300.0,
                                free_dofs=("pitch",))
    q_eq = static_equilibrium(model)
    assert np.all(q_eq[[0, 1, 2, 3, 5]] == 0.0)
    q0 = q_eq.copy()
    q0[4] += np.deg2rad(4.0)
    ds = simulate_platform(model, q0)
    period, _, _ = decay_period_damping(ds.time.values, ds.PtfmPitch.values, np.rad2deg(q_eq[4]))
    h, c, m = volturn.hydro, _linear_stiffness(volturn, model, q_eq), volturn.mass.matrix()
    omega = 0.2
    for _ in range(50):
        omega = np.sqrt(c[4, 4] / (m[4, 4] + np.interp(omega, h.omega, h.added_mass[:, 4, 4])))
    assert period == pytest.approx(2 * np.pi / omega, rel=0.002)
    assert abs(period - _eigen_period(volturn, model, q_eq, 4)) > 0.005 * period
    for name in ("PtfmSurge", "PtfmSway", "PtfmHeave", "PtfmRoll", "PtfmYaw", "PtfmTVxi", "PtfmRVxi"):
        assert np.all(ds[name].values == ds[name].values[0]), name


def test_free_dofs_are_named_and_checked(volturn):
    from fowtsim.errors import ModelError

    with pytest.raises(ModelError, match="free_dofs must be among"):
        PlatformModel.build(volturn, WaveRealisation.still_water(), dt=0.1, duration=1.0, free_dofs=("pich",))
    with pytest.raises(ModelError, match="distinct"):
        PlatformModel.build(volturn, WaveRealisation.still_water(), dt=0.1, duration=1.0,
                            free_dofs=("pitch", "pitch"))
