"""The rotor's damping matrix over platform DOFs from imposed motion
(:func:`fowtsim.cases.imposed_study.rotor_damping_matrix`). Kinds: paper (Fig. 14: the
baseline's negative and constant k_beta's positive pitch damping at 12 m/s), analytical
(the roll moment of the side force is its lever arm times the force; the modal damping
ratios of a diagonal matrix)."""

from __future__ import annotations

import numpy as np
import pytest

from fowtsim.cases.imposed_study import RotorDampingMatrix, rotor_damping_matrix
from fowtsim.errors import ModelError

COARSE = (20, 12)


def test_pitch_damping_has_the_sign_of_fig14(iea15):
    c = {name: rotor_damping_matrix(iea15, 12.0, name, dofs=("pitch",), rotor=COARSE, cycles=8).damping[0, 0]
         for name in ("baseline", "const_kbeta")}
    assert c["baseline"] < 0.0 < c["const_kbeta"]


def test_roll_moment_of_imposed_pitch_is_the_side_force_times_the_hub_height(iea15):
    """Imposed pitch gives the disk a vertical gradient of axial velocity (as shear does),
    hence an in-plane side force; about the reference point (the still-water line) its
    moment is minus the hub height times the force, to within the hub's own moments."""
    m = rotor_damping_matrix(iea15, 24.0, "modified", dofs=("sway", "roll", "pitch"), rotor=COARSE, cycles=8)
    side, roll = m.damping[0, 2], m.damping[1, 2]
    assert abs(side) > 1e6  # N s per rad/s of pitch rate: not a round-off
    assert roll == pytest.approx(-iea15.rotor.hub_height * side, rel=0.15)


def test_modal_damping_ratios_of_a_diagonal_matrix_and_of_a_coupled_one():
    w = 2 * np.pi * 0.04
    diag = RotorDampingMatrix(20.0, "x", ("roll", "pitch"), 0.04, np.diag([2e8, 6e8]), np.zeros((2, 2)))
    mass = np.diag([2e10, 3e10])
    np.testing.assert_allclose(diag.modal_damping_ratios(mass), sorted([2e8 / (2 * 2e10 * w), 6e8 / (2 * 3e10 * w)]))
    coupled = RotorDampingMatrix(20.0, "x", ("roll", "pitch"), 0.04, np.array([[3e8, 6e8], [9e8, 9e8]]),
                                 np.zeros((2, 2)))
    ratios = coupled.modal_damping_ratios(np.diag([2e10, 2e10]))
    assert ratios[0] < 0.0 < ratios[1]  # det C < 0: one mode driven, each DOF damped alone
    with pytest.raises(ModelError, match="mass must be"):
        coupled.modal_damping_ratios(np.eye(3))


def test_bad_dofs_are_named(iea15):
    with pytest.raises(ModelError, match="dofs must be among"):
        rotor_damping_matrix(iea15, 12.0, dofs=("rol",))
    with pytest.raises(ModelError, match="distinct"):
        rotor_damping_matrix(iea15, 12.0, dofs=("roll", "roll"))
