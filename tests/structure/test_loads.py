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


def _still_rotor(n):
    return np.zeros((n, 6)), np.zeros(n)


def test_blade_at_rest_horizontal_carries_its_own_weight(iea15):
    """No tilt, no cone, the platform and the rotor at rest, blade 1 horizontal (azimuth
    90 deg, moving down): the root moment is its weight's, in the rotor plane,
    sum m g s (the integral of the deck's mass distribution), and no out-of-plane part."""
    import dataclasses

    from fowtsim.sim.structure import blade_masses
    from fowtsim.structure.loads import blade_root_loads

    rotor = dataclasses.replace(iea15.rotor, shaft_tilt=0.0, cone_angle=0.0)
    turbine = dataclasses.replace(iea15, rotor=rotor)
    blade = turbine.rotor.blade
    masses = blade_masses(turbine)
    n = 2
    zero = np.zeros((n, 6))
    motion = platform_motion(zero, zero, zero)
    mx, my = blade_root_loads(masses, rotor.hub_radius, 0.0, motion, np.full(n, np.pi / 2), np.zeros(n),
                              np.zeros(n), np.zeros((n, 2)), shaft_to_inertial(0.0),
                              np.array([rotor.apex_offset[0], 0.0, rotor.hub_height]))
    s = blade.mass_span - blade.mass_span[0]
    m0, m1, s0, s1 = blade.mass_density[:-1], blade.mass_density[1:], s[:-1], s[1:]
    # the integral of m(s) s for the deck's density, linear between its stations
    by_hand = GRAVITY * np.sum((s1 - s0) / 6.0 * (m0 * (2 * s0 + s1) + m1 * (s0 + 2 * s1)))
    assert mx == pytest.approx(np.full(n, by_hand), rel=1e-9)
    assert my == pytest.approx(np.zeros(n), abs=1e-9 * by_hand)
    # upward (azimuth 0): the weight along the blade, no bending moment
    mx0, my0 = blade_root_loads(masses, rotor.hub_radius, 0.0, motion, np.zeros(n), np.zeros(n), np.zeros(n),
                                np.zeros((n, 2)), shaft_to_inertial(0.0),
                                np.array([rotor.apex_offset[0], 0.0, rotor.hub_height]))
    assert np.max(np.abs(np.concatenate([mx0, my0]))) < 1e-9 * by_hand


def test_spinning_coned_blade_centrifugal_moment(iea15):
    """Rotor at constant speed, no gravity: the centrifugal force of a blade coned upwind
    by gamma bends it back downwind (positive out-of-plane), sum m Omega^2 (s cos g) s sin g
    (arm s along the blade, the force perpendicular to the shaft at distance s cos g from it,
    the root at the hub radius adding R_h sin g cos g ... taken exactly by hand here)."""
    from fowtsim.sim.structure import blade_masses
    from fowtsim.structure.loads import blade_root_loads

    rotor = iea15.rotor
    masses = blade_masses(iea15)
    n, omega, g = 2, 0.8, rotor.cone_angle
    zero = np.zeros((n, 6))
    mx, my = blade_root_loads(masses, rotor.hub_radius, g, platform_motion(zero, zero, zero), np.full(n, 1.0),
                              np.full(n, omega), np.zeros(n), np.zeros((n, 2)), shaft_to_inertial(0.0),
                              np.zeros(3), gravity=0.0)
    s = masses.position[:, 2]
    radius = (rotor.hub_radius + s) * math.cos(g)          # distance from the shaft axis
    # centrifugal force m Omega^2 radius, outward from the axis; its moment about the root
    # (arm s along e_s): s e_s x F e_r = -s F sin(g) e_t -> out-of-plane (about -e_t) + s F sin(g)
    by_hand = np.sum(masses.mass * omega**2 * radius * s * math.sin(g))
    assert my == pytest.approx(np.full(n, by_hand), rel=1e-9)
    assert mx == pytest.approx(np.zeros(n), abs=1e-9 * abs(by_hand))
