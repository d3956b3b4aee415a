"""Quasi-static mooring against MoorPy (a field library): single lines and the whole
UMaineSemi system at zero and offset poses, fairlead tensions within 0.5 %."""

from __future__ import annotations

import numpy as np
import pytest

from fowtsim.io.moordyn_input import read_moordyn_input
from fowtsim.io.turbines import umaine_semi_dir
from fowtsim.mooring.catenary import catenary
from fowtsim.mooring.quasistatic import QuasiStaticLines, mooring_stiffness

moorpy = pytest.importorskip("moorpy")

RHO, G = 1025.0, 9.80665
EA, L, DIAM, MASS = 3.27e9, 850.0, 0.333, 685.0
W = (MASS - RHO * np.pi * DIAM**2 / 4) * G


@pytest.mark.parametrize("xf, zf, cb", [(779.6, 186.0, 0.0), (700.0, 186.0, 0.0), (800.0, 186.0, 0.0),
                                        (820.0, 190.0, 0.0), (760.0, 180.0, 0.5), (500.0, 50.0, 1.0)])
def test_single_line_matches_moorpy(xf, zf, cb):
    from moorpy.Catenary import catenary as mp_catenary

    h, v = catenary(xf, zf, L, EA, W, cb)
    ref = mp_catenary(xf, zf, L, EA, W, CB=cb)
    assert h == pytest.approx(-ref[2], rel=1e-6)
    assert v == pytest.approx(-ref[3], rel=1e-6)


def _moorpy_tensions(pose):
    """MoorPy's own reading of the MoorDyn file, with the fairlead points moved to the
    pose by scipy's rotation (independent of fowtsim's kinematics)."""
    from scipy.spatial.transform import Rotation

    path = umaine_semi_dir() / "IEA-15-240-RWT-UMaineSemi_MoorDyn.dat"
    ms = moorpy.System(file=str(path), depth=200.0, rho=RHO, g=G)
    rot = Rotation.from_euler("ZYX", pose[[5, 4, 3]]).as_matrix()
    for point in ms.pointList:
        if point.type == -1:
            point.setPosition(pose[:3] + rot @ np.array(point.r))
    ms.initialize()
    return np.array([line.TB for line in ms.lineList])


@pytest.mark.parametrize("pose", [
    np.zeros(6),
    np.array([10.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
    np.array([-15.0, 5.0, -1.0, 0.0, 0.0, 0.0]),
    np.array([8.0, 0.0, 0.5, 0.0, np.deg2rad(5.0), 0.0]),
    np.array([0.0, 0.0, 0.0, np.deg2rad(2.0), np.deg2rad(-3.0), np.deg2rad(4.0)]),
])
def test_system_fairlead_tensions_match_moorpy(pose):
    system = read_moordyn_input(umaine_semi_dir() / "IEA-15-240-RWT-UMaineSemi_MoorDyn.dat")
    _, tension = QuasiStaticLines.from_system(system, RHO, G).loads(pose)
    np.testing.assert_allclose(tension, _moorpy_tensions(pose), rtol=5e-3)


def test_zero_offset_tension_is_the_ecosystem_value():
    """MoorPy and MoorDyn give 2436.4 kN with g = 9.81 for the deck's lines."""
    system = read_moordyn_input(umaine_semi_dir() / "IEA-15-240-RWT-UMaineSemi_MoorDyn.dat")
    _, tension = QuasiStaticLines.from_system(system, RHO, 9.81).loads(np.zeros(6))
    assert tension[0] == pytest.approx(2436.4e3, rel=1e-4)


def test_stiffness_is_symmetric_and_positive_in_surge():
    system = read_moordyn_input(umaine_semi_dir() / "IEA-15-240-RWT-UMaineSemi_MoorDyn.dat")
    k = mooring_stiffness(QuasiStaticLines.from_system(system, RHO, G))
    assert k[0, 0] > 0 and k[0, 0] == pytest.approx(k[1, 1], rel=1e-3)
    assert k[0, 4] == pytest.approx(k[4, 0], rel=0.02)
