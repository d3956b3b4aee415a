"""The BEMT against the Cp/Ct tables ROSCO's toolbox wrote for the IEA 15 MW rotor
(Cp_Ct_Cq.IEA15MW.txt in the rosco package). Kind: cross-code.

ROSCO computed its table with CCBlade at 10.74 m/s with shear exponent 0.2, shaft tilt
and precone from the deck, so the comparison is made under the same conditions.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.interpolate import RectBivariateSpline

from fowtsim.aero.rotor import RotorDisk
from fowtsim.aero.steady import performance_surfaces

ROSCO_WIND = 10.74
ROSCO_SHEAR = 0.2


@pytest.fixture(scope="module")
def disk(iea15):
    return RotorDisk.from_rotor(iea15.rotor, 50, 36)


def test_cp_ct_over_operating_range(disk, rosco_table):
    t = rosco_table
    tsr = t.tsr[(t.tsr >= 6) & (t.tsr <= 11)]
    pitch = t.pitch_deg[(t.pitch_deg >= 0) & (t.pitch_deg <= 10)]
    ours = performance_surfaces(disk, tsr, pitch, ROSCO_WIND, ROSCO_SHEAR)
    it = np.searchsorted(t.tsr, tsr)
    ip = np.searchsorted(t.pitch_deg, pitch)
    ref_cp = t.cp[np.ix_(it, ip)]
    ref_ct = t.ct[np.ix_(it, ip)]
    assert np.max(np.abs(ours.cp.values - ref_cp)) < 0.02
    assert np.max(np.abs(ours.ct.values - ref_ct)) < 0.02


def test_peak_cp_and_its_tsr(disk, rosco_table):
    t = rosco_table
    # rounded so that grid points are exact decimals and the 0.5 bound is not at the mercy of round-off
    tsr = np.round(np.arange(7.0, 10.51, 0.1), 10)
    pitch = np.arange(-3.0, 2.01, 0.25)
    ours = performance_surfaces(disk, tsr, pitch, ROSCO_WIND, ROSCO_SHEAR).cp.values
    ref = RectBivariateSpline(t.tsr, t.pitch_deg, t.cp, kx=3, ky=3)(tsr, pitch)
    i, _ = np.unravel_index(np.argmax(ours), ours.shape)
    k, _ = np.unravel_index(np.argmax(ref), ref.shape)
    assert abs(ours.max() / ref.max() - 1.0) < 0.02
    assert abs(tsr[i] - tsr[k]) <= 0.5
