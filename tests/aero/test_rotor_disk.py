"""Rotor-disk sums: invariance under the azimuthal discretisation and the moments of a
non-uniform inflow. Kind: invariance."""

from __future__ import annotations

import dataclasses

import numpy as np

from fowtsim.aero.rotor import HUB_FX, HUB_FY, HUB_FZ, HUB_MX, HUB_MY, HUB_MZ, RotorDisk, disk_loads
from fowtsim.aero.steady import steady_inflow


def test_axisymmetric_inflow_independent_of_azimuthal_sectors(iea15):
    rotor = dataclasses.replace(iea15.rotor, shaft_tilt=0.0)
    loads = []
    for n_azimuth in (1, 7, 36):
        disk = RotorDisk.from_rotor(rotor, 50, n_azimuth)
        loads.append(disk_loads(disk, steady_inflow(disk, 11.0), 0.75, 0.02))
    for hub in loads[1:]:
        np.testing.assert_allclose(hub[[HUB_FX, HUB_MX]], loads[0][[HUB_FX, HUB_MX]], rtol=1e-9)
    hub = loads[-1]
    scale = abs(hub[HUB_FX])
    for k in (HUB_FY, HUB_FZ):
        assert abs(hub[k]) < 1e-9 * scale
    for k in (HUB_MY, HUB_MZ):
        assert abs(hub[k]) < 1e-9 * scale * rotor.tip_radius


def test_shear_gives_out_of_plane_moment(iea15):
    rotor = dataclasses.replace(iea15.rotor, shaft_tilt=0.0)
    disk = RotorDisk.from_rotor(rotor, 50, 36)
    hub = disk_loads(disk, steady_inflow(disk, 11.0, shear_exponent=0.2), 0.75, 0.02)
    # more thrust on the upper half: the moment (z e_z) x (F e_x) points along +y
    assert hub[HUB_MY] > 0.01 * hub[HUB_FX] * rotor.tip_radius / 4
    # the moment arm of the thrust imbalance is a fraction of the tip radius
    assert hub[HUB_MY] < hub[HUB_FX] * rotor.tip_radius


def test_uniform_inflow_matches_single_annulus_on_tilted_rotor(iea15):
    """With tilt the sectors see skewed inflow; thrust still within 2 % of cos^2(tilt) scaling."""
    disk = RotorDisk.from_rotor(iea15.rotor, 50, 36)
    flat = RotorDisk.from_rotor(dataclasses.replace(iea15.rotor, shaft_tilt=0.0), 50, 36)
    v, omega = 9.0, 0.67
    tilted = disk_loads(disk, steady_inflow(disk, v), omega, 0.0)[HUB_FX]
    axial = disk_loads(flat, steady_inflow(flat, v * np.cos(iea15.rotor.shaft_tilt)), omega, 0.0)[HUB_FX]
    assert abs(tilted / axial - 1) < 0.02


def test_stations_solved_in_parallel_give_the_same_loads_bit_for_bit(iea15):
    """threads > 1 (issue 15): the stations are solved on numba's pool and their loads
    summed in the serial order, so a warm-started sequence of solves in sheared inflow gives
    exactly the serial numbers (and the same residual evaluations), not merely close ones."""
    import numba
    import pytest

    from fowtsim._numerics import set_threads
    from fowtsim.aero.rotor import BemtState, ParallelDiskArrays

    if int(numba.config.NUMBA_NUM_THREADS) < 2:
        pytest.skip("numba's pool has one thread on this machine")
    disk = RotorDisk.from_rotor(iea15.rotor, 50, 36)
    assert isinstance(disk.with_threads(2).arrays(), ParallelDiskArrays)
    assert not isinstance(disk.arrays(), ParallelDiskArrays)
    wind = steady_inflow(disk, 11.0, shear_exponent=0.2)
    results = {}
    for threads in (1, 2):
        d = disk.with_threads(threads)
        set_threads(threads)
        state, loads = BemtState.empty(d), []
        for k in range(4):  # cold, then warm starts from a changing operating point
            loads.append(disk_loads(d, wind * (1.0 + 0.01 * k), 0.75 + 0.002 * k, 0.02, state))
        results[threads] = (np.array(loads), state.n_evals, state.sectors.copy())
    set_threads(1)
    assert np.array_equal(results[1][0], results[2][0])
    assert results[1][1] == results[2][1] > 0
    assert np.array_equal(results[1][2], results[2][2])


def test_threads_must_be_a_whole_number_at_least_one(iea15):
    import pytest

    from fowtsim.model.rotor import ModelError

    disk = RotorDisk.from_rotor(iea15.rotor, 10, 4)
    for bad in (0, -1, 1.5):
        with pytest.raises(ModelError, match="threads must be a whole number >= 1"):
            disk.with_threads(bad)
