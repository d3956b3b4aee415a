"""Rotor inertia for Eq. (9). Kind: analytical and cross-source."""

from __future__ import annotations

import dataclasses

import numpy as np

from fowtsim.model.turbine import Drivetrain


def test_uniform_blade_matches_rod_formula(iea15):
    rotor = iea15.rotor
    blade = dataclasses.replace(rotor.blade, mass_span=np.linspace(0, rotor.blade.length, 2001),
                                mass_density=np.full(2001, 500.0))
    turbine = dataclasses.replace(iea15, rotor=dataclasses.replace(rotor, blade=blade),
                                  drivetrain=Drivetrain())
    rh, rt = rotor.hub_radius, rotor.tip_radius
    expected = rotor.n_blades * 500.0 * (rt**3 - rh**3) / 3.0 * np.cos(rotor.cone_angle) ** 2
    assert abs(turbine.rotor_inertia / expected - 1) < 1e-6


def test_deck_and_windio_blades_agree(iea15, iea15_windio):
    assert abs(iea15_windio.blade_inertia / iea15.blade_inertia - 1) < 0.05
    # deck: blades + hub 969952 + generator 1836784 kg m^2
    assert abs(iea15.rotor_inertia - (3 * iea15.blade_inertia + 969952 + 1836784)) < 1.0
