"""Hydrodynamic force kernels: the retardation kernel carries the database's A(omega)
(Ogilvie's relation), excitation at a displaced position is the phase-shifted linear
excitation, Morison drag on a platform moving in still water is the analytic sum over
members, and the model's restoring matches the WAMIT .hst (+ weight) terms."""

from __future__ import annotations

import numpy as np
import pytest

from fowtsim.hydro.excitation import ExcitationComponents, excitation_force
from fowtsim.hydro.hydrostatics import gravity_stiffness
from fowtsim._numerics.wrench import add_forces
from fowtsim.hydro.morison import DragStrips, morison_strip_forces
from fowtsim.hydro.radiation import added_mass_from_kernel, retardation_kernel
from fowtsim.sim.drivers import static_loads
from fowtsim.sim.platform import PlatformModel
from fowtsim.waves import WaveRealisation


def test_kernel_reproduces_the_frequency_dependent_added_mass(volturn):
    h = volturn.hydro
    dt = 0.05
    kernel = retardation_kernel(h, np.arange(0, 120.0 + dt / 2, dt))
    omega = h.omega[(h.omega > 0.3) & (h.omega < 2.5)]
    a_rec = added_mass_from_kernel(kernel, dt, h.added_mass_inf, omega)
    a_db = np.stack([np.interp(omega, h.omega, h.added_mass[:, i, i]) for i in range(6)], 1)
    for i in (0, 2, 4):  # surge, heave, pitch
        np.testing.assert_allclose(a_rec[:, i, i], a_db[:, i], rtol=0.03)
    # the memory has died out by the HydroDyn default of 60 s
    assert np.abs(kernel[int(60 / dt):, 2, 2]).max() < 0.02 * np.abs(kernel[:, 2, 2]).max()


def test_excitation_at_a_displaced_position_is_phase_shifted(volturn):
    waves = WaveRealisation.regular(2.0, 12.0, depth=volturn.water_depth)
    exc = ExcitationComponents.build(volturn.hydro, waves)
    x = volturn.hydro.excitation_at_heading(0.0)
    om, k = waves.omega[0], waves.wave_number[0]
    xi = np.array([np.interp(om, volturn.hydro.omega, x[:, d].real)
                   + 1j * np.interp(om, volturn.hydro.omega, x[:, d].imag) for d in range(6)])
    for t, surge in ((0.0, 0.0), (3.1, 0.0), (3.1, 25.0), (7.0, -12.0)):
        out = np.zeros(6)
        excitation_force(t, surge, 0.0, exc.omega, exc.kx, exc.ky, exc.phase, exc.coeff_re,
                         exc.coeff_im, 1.0, out)
        expected = (1.0 * xi * np.exp(1j * (om * t - k * surge))).real
        np.testing.assert_allclose(out, expected, rtol=1e-10, atol=1e-6 * np.abs(xi).max())


def test_excitation_of_an_irregular_sea_late_in_an_hour(volturn):
    """A thousand JONSWAP components at t = 3600 s (phases of ~1e4 rad) and a displaced
    platform: the compiled sum equals the complex exponential sum (numpy's sin and cos)."""
    waves = WaveRealisation.irregular_jonswap(8.5, 13.1, gamma=2.75, duration=3600.0, dt=0.0655, seed=1,
                                              depth=volturn.water_depth)
    exc = ExcitationComponents.build(volturn.hydro, waves)
    assert waves.omega.size > 500
    coeff = exc.coeff_re + 1j * exc.coeff_im
    for t, surge, sway in ((3599.9, 17.3, -0.4), (1234.5, -3.0, 2.0)):
        out = np.zeros(6)
        excitation_force(t, surge, sway, exc.omega, exc.kx, exc.ky, exc.phase, exc.coeff_re, exc.coeff_im,
                         0.5, out)
        theta = exc.omega * t - exc.kx * surge - exc.ky * sway + exc.phase
        expected = 0.5 * (coeff * np.exp(1j * theta)).real.sum(axis=1)
        np.testing.assert_allclose(out, expected, rtol=1e-12, atol=1e-12 * np.abs(expected).max())


def test_morison_drag_of_a_platform_moving_in_still_water(volturn):
    """Surge: the 4 columns (20 m below water) and the two pontoons at +-60 deg see the
    normal flow u sin 60 on their 7 m high sides; heave: only the 12.5 m wide pontoon
    tops and bottoms see flow (rectangular members split the normal velocity)."""
    strips = DragStrips.from_members(volturn.members, 1025.0, strip_length=1.0)
    rho, cd, length = 1025.0, 0.8, 40.5
    for dof, speed in ((0, 1.3), (2, 0.7)):
        v = np.zeros(6)
        v[dof] = speed
        out = np.zeros(6)
        points = np.empty((strips.n_strips, 6))
        morison_strip_forces(np.zeros(6), v, np.eye(3), strips.position, strips.axis, strips.section_a,
                             strips.section_b, strips.coefficient, np.zeros((strips.n_strips, 3)), points)
        add_forces(points, out)  # as the loop's sum_platform_loads adds them
        if dof == 0:
            columns = 0.5 * rho * cd * 20.0 * (10.0 + 3 * 12.5) * speed**2
            pontoons = 2 * 0.5 * rho * cd * 7.0 * length * speed**2 * np.sin(np.pi / 3) ** 3
            assert out[0] == pytest.approx(-(columns + pontoons), rel=1e-3)
            assert abs(out[1]) < 1e-6 * abs(out[0]) and abs(out[2]) < 1e-6 * abs(out[0])
        else:
            assert out[2] == pytest.approx(-3 * 0.5 * rho * cd * 12.5 * length * speed**2, rel=1e-3)
            assert abs(out[0]) < 1e-6 * abs(out[2])


def test_restoring_matches_wamit_hst_and_weight(volturn):
    model = PlatformModel.build(volturn, WaveRealisation.still_water(), dt=0.1, duration=1.0,
                                mooring_model="none")
    step = np.array([0.05, 0.05, 0.05, 1e-4, 1e-4, 1e-4])
    c = np.zeros((6, 6))
    for j in range(6):
        dq = np.zeros(6)
        dq[j] = step[j]
        c[:, j] = -(static_loads(model, dq) - static_loads(model, -dq)) / (2 * step[j])
    weight = volturn.mass.mass * volturn.hydro.gravity
    expected = volturn.hydro.hydrostatic_stiffness + gravity_stiffness(weight, volturn.mass.center_of_mass)
    for i, j in ((2, 2), (3, 3), (4, 4), (2, 4)):
        assert c[i, j] == pytest.approx(expected[i, j], rel=1e-4, abs=1e-6 * expected[4, 4])


def _memory_by_numpy(memory, history, head):
    """-sum over lags 1..n-1 of K(m dt) v(t - m dt), straight from the pairs' kernels."""
    n = memory.n_lags
    past = history[(head - np.arange(1, n)) % n]  # (n - 1, 6): m = 1 first
    force = np.zeros(6)
    for p, (d, c) in enumerate(zip(memory.row, memory.col)):
        force[d] -= np.dot(memory.kernel[1:, p], past[:, c])
    return force


@pytest.mark.parametrize("relative_tolerance", [1e-4, 1e-9])
def test_radiation_memory_sum_against_a_direct_convolution(volturn, relative_tolerance):
    """Both forms of the memory sum (two pairs a force DOF in registers; the general one
    when a DOF keeps more pairs) against numpy's, and the same bits as each other."""
    from fowtsim.hydro.radiation import RadiationMemory, memory_force_history

    memory = RadiationMemory.build(volturn.hydro, 13.1 / 200, 60.0, relative_tolerance=relative_tolerance)
    row_kernel, row_col = memory.by_force_row()
    most_pairs = np.bincount(memory.row, minlength=6).max()
    assert (row_col.size == 12) == (most_pairs <= 2)
    if relative_tolerance == 1e-4:
        assert row_col.size == 12  # VolturnUS-S: surge-pitch and sway-roll, so the unrolled form
    else:
        assert most_pairs > 2      # more pairs kept: the general sum
    rng = np.random.default_rng(3)
    history = rng.normal(size=(memory.n_lags, 6)) * np.array([1.0, 1.0, 0.5, 0.02, 0.02, 0.01])
    empty_kernel, empty_col = np.zeros(0), np.zeros(0, np.uint64)
    for head in (0, 1, 400, memory.n_lags - 1):
        fast = np.zeros(6)
        general = np.zeros(6)
        memory_force_history(memory.kernel, memory.row, memory.col, row_kernel, row_col, history, head, fast)
        memory_force_history(memory.kernel, memory.row, memory.col, empty_kernel, empty_col, history, head, general)
        np.testing.assert_array_equal(fast, general)
        reference = _memory_by_numpy(memory, history, head)
        scale = np.abs(memory.kernel).max() * np.abs(history).max() * memory.n_lags
        np.testing.assert_allclose(fast, reference, rtol=0, atol=1e-15 * scale)
