"""The curved blade (precurve and presweep): its geometry, its limits and its effect on the
IEA 15 MW rotor. Kind: analytic (geometry), cross-code (windIO against the deck)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from fowtsim.aero.rotor import RotorDisk
from fowtsim.aero.steady import SteadyRotor


def test_deck_and_windio_give_the_same_precurve(iea15, iea15_windio):
    a, b = iea15.rotor.blade, iea15_windio.rotor.blade
    tip = a.precurve[-1]
    assert tip == pytest.approx(-4.0, abs=0.01)  # 4 m upwind at the tip
    # AeroDyn gives the aerodynamic centre, windIO the reference axis: within 0.1 m
    assert np.interp(b.span, a.span, a.precurve) == pytest.approx(b.precurve, abs=0.1)


def test_station_geometry_of_the_curved_blade(iea15):
    disk = RotorDisk.from_rotor(iea15.rotor, 50, 36, geometry="curved")
    blade, gamma = iea15.rotor.blade, iea15.rotor.cone_angle
    # the station at the tip: offset 4 m upwind of the coned pitch axis
    crv = np.interp(disk.r[-1] - disk.rotor.hub_radius, blade.span, blade.precurve)
    assert disk.axial_offset[-1] == pytest.approx(-disk.r[-1] * np.sin(gamma) + crv * np.cos(gamma), rel=1e-12)
    # the normal is perpendicular to the blade's tangent (from neighbouring stations)
    p = disk.positions[:, 0, :]
    tangent = (p[2:] - p[:-2]) / np.linalg.norm(p[2:] - p[:-2], axis=1)[:, None]
    assert np.max(np.abs(np.sum(tangent * disk.e_n[1:-1, 0, :], axis=1))) < 2e-3
    # the element lengths add up to the length of the curve
    fine = np.linspace(0.0, blade.length, 20001)
    curve = np.stack([fine, np.interp(fine, blade.span, blade.precurve),
                      np.interp(fine, blade.span, blade.presweep)], axis=1)
    length = np.sum(np.linalg.norm(np.diff(curve, axis=0), axis=1))
    assert disk.ds.sum() == pytest.approx(length, rel=1e-3)
    assert disk.ds.sum() > blade.length
    # the local cone grows towards the tip as the blade bends upwind
    assert np.degrees(disk.cone[-1]) == pytest.approx(4.0 + 5.7, abs=0.3)  # the deck's BlCrvAng at the tip: -5.77


def test_a_blade_without_curvature_is_the_straight_blade(iea15):
    blade = dataclasses.replace(iea15.rotor.blade, precurve=np.zeros(0), presweep=np.zeros(0))
    rotor = dataclasses.replace(iea15.rotor, blade=blade)
    straight = SteadyRotor(RotorDisk.from_rotor(iea15.rotor, 30, 12)).coefficients(9.0, 0.0, 10.0)
    curved = SteadyRotor(RotorDisk.from_rotor(rotor, 30, 12, geometry="curved")).coefficients(9.0, 0.0, 10.0)
    assert curved == straight


def test_precurve_lowers_thrust_and_power_at_the_design_point(iea15):
    """The tips bent upwind face the wind at a larger cone angle: the issue measured Ct
    lower by about 0.0063 at TSR 9, pitch 0 (6 deg tilt, 4 deg precone)."""
    coeff = {g: SteadyRotor(RotorDisk.from_rotor(iea15.rotor, 50, 36, geometry=g)).coefficients(9.0, 0.0, 10.0)
             for g in ("straight", "curved")}
    d_cp = coeff["curved"][0] - coeff["straight"][0]
    d_ct = coeff["curved"][1] - coeff["straight"][1]
    assert d_ct == pytest.approx(-0.0063, rel=0.15)
    assert -0.008 < d_cp < -0.003


def test_blade_root_moments_of_a_curved_blade_are_the_cross_product_of_its_loads(iea15):
    """RootMxc/RootMyc of a curved blade (issue 13): the aerodynamic root moments equal
    sum (p - p_root) x F over the blade's stations, from the sector positions and force
    vectors themselves, in the blade's coned frame (x_c the coned normal, y_c against the
    motion, z_c the straight pitch axis); the precurve and the lean of the local normal
    change the flap moment by more than this test's tolerance, so leaving them out fails."""
    from fowtsim.aero import bemt
    from fowtsim.aero.rotor import BemtState, blade_root_aero, disk_loads
    from fowtsim.aero.steady import steady_inflow

    rotor = iea15.rotor
    disk = RotorDisk.from_rotor(rotor, 30, 12, geometry="curved")
    state = BemtState.empty(disk)
    disk_loads(disk, steady_inflow(disk, 10.0, shear_exponent=0.2), 0.8, 0.0, state)
    arrays = disk.arrays()
    n_t = disk.n_azimuth
    j = 3
    psi = (j + 0.5) * 2 * np.pi / n_t  # blade 1 on sector j's centre: no azimuth interpolation
    root = np.zeros(6)
    blade_root_aero(psi, arrays, state.sectors, root)
    g = rotor.cone_angle
    e_x = np.array([1.0, 0.0, 0.0])
    e_r, e_t = disk.e_r[j], disk.e_t[j]
    z_c, x_c, y_c = np.cos(g) * e_r - np.sin(g) * e_x, np.cos(g) * e_x + np.sin(g) * e_r, -e_t
    moment = np.zeros(3)
    for i in range(disk.n_radial):
        s = state.sectors[i, j]
        q = 0.5 * rotor.air_density * disk.chord[i] * disk.ds[i] * s[bemt.OUT_W] ** 2
        force = q * (s[bemt.OUT_CN] * disk.e_n[i, j] + s[bemt.OUT_CT] * e_t)
        moment += np.cross(disk.positions[i, j] - rotor.hub_radius * z_c, force)
    np.testing.assert_allclose([root[0], root[1]], [moment @ x_c, moment @ y_c], rtol=1e-10)
    straight_arm = [np.sum(0.5 * rotor.air_density * disk.chord * disk.ds * (disk.r - rotor.hub_radius)
                           * state.sectors[:, j, bemt.OUT_W] ** 2 * state.sectors[:, j, bemt.OUT_CN])]
    assert abs(straight_arm[0] - root[1]) > 1e-6 * abs(root[1])  # the curvature is not negligible here
