"""Rigid-structure load channels against hand calculations (static tilted tower, imposed
harmonic pitch) and against OpenFAST v5 on the UMaineSemi deck. Kind: analytic and
cross-code."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from fowtsim._numerics import rotation_xyz
from fowtsim.aero.steady import shaft_to_inertial
from fowtsim.structure.loads import GRAVITY, RotorLoadsSeries, platform_motion, rotation_matrices, structural_loads

ROOT = Path(__file__).resolve().parents[2]
OPENFAST = ROOT.parent / "shared" / "validation" / "openfast"


def _geometry(turbine):
    rotor = turbine.rotor
    return shaft_to_inertial(rotor.shaft_tilt), np.array([rotor.apex_offset[0], 0.0, rotor.hub_height])


def test_rotation_matrices_are_the_platform_rotation():
    rng = np.random.default_rng(3)
    angles = rng.normal(0.0, 0.2, (5, 3))
    want = np.empty((3, 3))
    for k, a in enumerate(rotation_matrices(angles)):
        rotation_xyz(angles[k, 0], angles[k, 1], angles[k, 2], want)
        assert a == pytest.approx(want, abs=1e-15)


def test_static_tilted_tower_under_thrust_and_gravity(iea15):
    """Platform pitched 5 deg at rest, thrust T along the tilted shaft: by hand, in the
    tower's axes, TwrBsMyt = T (cos(tau) h_apex + sin(tau) x_apex) + sum m g (h sin(theta)
    + x cos(theta)) (thrust lever, overhang, P-delta), TwrBsFxt = T cos(tau) +
    W sin(theta), TwrBsFzt = -T sin(tau) - W cos(theta)."""
    s = iea15.structure
    shaft, apex = _geometry(iea15)
    theta, thrust, n = np.deg2rad(5.0), 2.0e6, 3
    q = np.zeros((n, 6))
    q[:, 4] = theta
    zero = np.zeros((n, 6))
    hub = np.zeros((n, 6))
    hub[:, 0] = thrust
    rotor = RotorLoadsSeries(hub, np.zeros(n), np.zeros(n), np.ones(n))
    loads = structural_loads(s, platform_motion(q, zero, zero), rotor, shaft, apex)
    tau = iea15.rotor.shaft_tilt  # the shaft's downwind end points down by the tilt
    masses = s.above_tower_base
    h = masses.position[:, 2] - s.tower_base_height
    x = masses.position[:, 0]
    weight = masses.total * GRAVITY
    h_apex, x_apex = apex[2] - s.tower_base_height, apex[0]
    my = (thrust * (math.cos(tau) * h_apex + math.sin(tau) * x_apex)
          + GRAVITY * np.sum(masses.mass * (h * math.sin(theta) + x * math.cos(theta))))
    assert loads["TwrBsMyt"] == pytest.approx(np.full(n, my), rel=1e-12)
    assert loads["TwrBsFxt"] == pytest.approx(np.full(n, thrust * math.cos(tau) + weight * math.sin(theta)), rel=1e-12)
    assert loads["TwrBsFzt"] == pytest.approx(np.full(n, -thrust * math.sin(tau) - weight * math.cos(theta)),
                                              rel=1e-12)
    assert loads["TwrBsMxt"] == pytest.approx(np.zeros(n), abs=1e-6 * abs(my))
    # the shaft: thrust plus the rotor's weight along the shaft, which points down by tau + theta
    assert loads["LSShftFxa"] == pytest.approx(
        np.full(n, thrust + s.rotor.total * GRAVITY * math.sin(tau + theta)), rel=1e-12)


def test_harmonic_pitch_in_still_air(iea15):
    """Pitch theta = A sin(w t) about the reference point, no rotor loads: the tower-base
    moment is the rigid body's gravity and inertia, by hand in the tower's axes
    M_y = sum m [g (h sin + x cos)(theta) - (d_z a_x - d_x a_z)] - theta'' sum I_yy with
    a_x = theta'' z - theta'^2 x, a_z = -theta'' x - theta'^2 z (body point (x, z) from the
    reference point, d from the tower base)."""
    s = iea15.structure
    shaft, apex = _geometry(iea15)
    amp, w = np.deg2rad(2.0), 2 * np.pi / 27.0
    t = np.linspace(0.0, 54.0, 541)
    th, thd, thdd = amp * np.sin(w * t), amp * w * np.cos(w * t), -amp * w * w * np.sin(w * t)
    q, v, a = np.zeros((t.size, 6)), np.zeros((t.size, 6)), np.zeros((t.size, 6))
    q[:, 4], v[:, 4], a[:, 4] = th, thd, thdd
    rotor = RotorLoadsSeries(np.zeros((t.size, 6)), np.zeros(t.size), np.zeros(t.size), np.ones(t.size))
    loads = structural_loads(s, platform_motion(q, v, a), rotor, shaft, apex)
    m = s.above_tower_base
    x, z = m.position[:, 0], m.position[:, 2]
    dz = z - s.tower_base_height
    ax = thdd[:, None] * z - thd[:, None] ** 2 * x
    az = -thdd[:, None] * x - thd[:, None] ** 2 * z
    gravity = GRAVITY * (dz * np.sin(th)[:, None] + x * np.cos(th)[:, None])
    want = np.sum(m.mass * (gravity - (dz * ax - x * az)), axis=1) - thdd * np.sum(m.inertia[:, 1, 1])
    scale = np.max(np.abs(want))
    assert np.max(np.abs(loads["TwrBsMyt"] - want)) < 0.01 * scale
    # the inertia is not small here: without it the moment is off by far more than 1 %
    assert np.max(np.abs(want - np.sum(m.mass * gravity, axis=1))) > 0.05 * scale


@pytest.mark.skipif(not OPENFAST.is_dir(), reason="the shared OpenFAST reference runs are not here")
def test_tower_and_shaft_loads_against_openfast_quasi_steady():
    """Case A2 (quasi-steady BEM, rigid structure, ROSCO, 12 m/s, H 5 m T 10 s) against
    examples/validation/openfast_caseA2_quasi_steady.yaml: TwrBsMyt and YawBrFxp mean
    within 5 %, std within 15 % (issue 13); the shaft thrust RotThrust against ElastoDyn's,
    the aerodynamic RtFldFxh against AeroDyn's; the rotor within 5 % (issue 12)."""
    import fowtsim

    ds = fowtsim.simulate(ROOT / "examples/validation/openfast_caseA2_quasi_steady.yaml").dataset
    ds = ds.sel(time=slice(300.0, None))
    ref = pd.read_csv(OPENFAST / "caseA2-key_channels.csv.gz")
    ref = ref[ref["Time[s]"] >= 300.0]
    stats = json.loads((OPENFAST / "caseA2-stats_last300.json").read_text())
    for ours, theirs in (("TwrBsMyt", "TwrBsMyt[kN-m]"), ("YawBrFxp", "YawBrFxp[kN]"), ("RotThrust", "RotThrust[kN]")):
        assert float(ds[ours].mean()) == pytest.approx(ref[theirs].mean(), rel=0.05), ours
        assert float(ds[ours].std()) == pytest.approx(ref[theirs].std(), rel=0.15), ours
    assert float(ds.RtFldFxh.mean()) == pytest.approx(stats["RtFldFxh"]["mean"] * 1e-3, rel=0.05)
    assert float(ds.RotThrust.mean()) > float(ds.RtFldFxh.mean()) + 300.0  # the rotor's weight along the shaft
    for ours, theirs in (("RotSpeed", "RotSpeed"), ("BldPitch1", "BldPitch1"), ("PtfmPitch", "PtfmPitch")):
        assert float(ds[ours].std()) == pytest.approx(stats[theirs]["std"], rel=0.05), ours
    assert float(ds.RtFldFxh.std()) == pytest.approx(stats["RtFldFxh"]["std"] * 1e-3, rel=0.05)
    assert float(ds.PtfmPitch.mean()) == pytest.approx(stats["PtfmPitch"]["mean"], rel=0.05)
