"""The windIO and OpenFAST-deck descriptions of the IEA 15 MW rotor agree. Kind: cross-code."""

from __future__ import annotations

from fowtsim.aero.rotor import RotorDisk
from fowtsim.aero.steady import SteadyRotor


def test_cp_at_design_point(iea15, iea15_windio):
    cps = []
    for turbine in (iea15, iea15_windio):
        steady = SteadyRotor(RotorDisk.from_rotor(turbine.rotor, 50, 36))
        cps.append(steady.coefficients(9.0, 0.0, 10.0)[0])
    assert abs(cps[1] / cps[0] - 1.0) < 0.01, cps


def test_geometry_agrees(iea15, iea15_windio):
    a, b = iea15.rotor, iea15_windio.rotor
    assert abs(a.tip_radius - b.tip_radius) < 0.01
    assert abs(a.hub_height - b.hub_height) < 0.01
    assert abs(a.cone_angle - b.cone_angle) < 1e-9
    assert abs(a.shaft_tilt - b.shaft_tilt) < 1e-9
