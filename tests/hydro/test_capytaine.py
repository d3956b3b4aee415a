"""Capytaine (BEM) on a coarse mesh built from the platform members against the WAMIT
database shipped with the deck (cross-code): diagonal surge/heave/pitch added mass and
damping and excitation magnitudes within 10 %; the cache makes a second call free."""

from __future__ import annotations

import numpy as np
import pytest

pytest.importorskip("capytaine")

from fowtsim.hydro import capytaine_bridge as bridge  # noqa: E402
from fowtsim.hydro.capytaine_bridge import platform_mesh, solve_platform  # noqa: E402
from fowtsim.io.capytaine import hydro_database_from_capytaine  # noqa: E402

OMEGA = np.array([0.6, 0.8, 1.0])
PANEL = 3.0


@pytest.fixture(scope="module")
def capy(volturn, tmp_path_factory):
    cache = tmp_path_factory.mktemp("capytaine-cache")
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("FOWTSIM_CACHE_DIR", str(cache))
        ds = solve_platform(volturn.members, OMEGA, water_depth=volturn.water_depth, panel_size=PANEL)
        # a second call must not mesh or solve again
        mp.setattr(bridge, "platform_mesh", lambda *a, **k: pytest.fail("solved again despite the cache"))
        again = solve_platform(volturn.members, OMEGA, water_depth=volturn.water_depth, panel_size=PANEL)
    return hydro_database_from_capytaine(ds), hydro_database_from_capytaine(again), cache


def _at(db, omega, i):
    return (np.interp(omega, db.omega, db.added_mass[:, i, i]),
            np.interp(omega, db.omega, db.radiation_damping[:, i, i]),
            np.abs(np.interp(omega, db.omega, db.excitation_at_heading(0.0)[:, i].real)
                   + 1j * np.interp(omega, db.omega, db.excitation_at_heading(0.0)[:, i].imag)))


def test_capytaine_agrees_with_wamit(volturn, capy):
    db = capy[0]
    for i in (0, 2, 4):
        for w in OMEGA:
            a, b, x = _at(db, w, i)
            a_ref, b_ref, x_ref = _at(volturn.hydro, w, i)
            assert a == pytest.approx(a_ref, rel=0.10), (i, w, "A")
            assert b == pytest.approx(b_ref, rel=0.10), (i, w, "B")
            assert x == pytest.approx(x_ref, rel=0.10), (i, w, "X")
    assert db.hydrostatic_stiffness[2, 2] == pytest.approx(volturn.hydro.hydrostatic_stiffness[2, 2], rel=0.03)
    assert db.displaced_volume == pytest.approx(volturn.hydro.displaced_volume, rel=0.05)
    # e^{+i omega t} after conversion: the excitation phase matches WAMIT's in heave
    x_c = db.excitation_at_heading(0.0)[1, 2]
    x_w = volturn.hydro.excitation_at_heading(0.0)
    x_w = np.interp(0.8, volturn.hydro.omega, x_w[:, 2].real) + 1j * np.interp(0.8, volturn.hydro.omega, x_w[:, 2].imag)
    assert abs(np.angle(x_c / x_w)) < np.deg2rad(10)


def test_second_call_comes_from_the_cache(capy):
    full, cached, cache = capy
    np.testing.assert_allclose(cached.added_mass, full.added_mass)
    np.testing.assert_allclose(cached.excitation, full.excitation)
    assert len(list((cache / "capytaine").glob("platform_*.nc"))) == 1


def test_mesh_is_closed_below_the_water_plane(volturn):
    mesh = platform_mesh(volturn.members, PANEL)
    net = (mesh.faces_normals * mesh.faces_areas[:, None]).sum(axis=0)
    # a closed hull cut at z = 0: the open water plane is the only imbalance
    water_plane = 3 * np.pi * 12.5**2 / 4 + np.pi * 10.0**2 / 4
    assert net[2] == pytest.approx(-water_plane, rel=0.05)
    assert np.all(mesh.faces_centers[:, 2] < 1e-9)
