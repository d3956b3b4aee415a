"""WAMIT reader: redimensionalisation on a hand-built file (analytic), the UMaineSemi
database against the platform geometry (cross-code), and bad files."""

from __future__ import annotations

import numpy as np
import pytest

from fowtsim.io.errors import InputFileError
from fowtsim.io.wamit import read_wamit, read_wamit_1, read_wamit_3, read_wamit_hst

RHO, G = 1025.0, 9.80665


def _write_small(tmp_path, ulen):
    root = tmp_path / "body"
    (tmp_path / "body.1").write_text(
        "-1.0 1 1 2.0\n 0.0 1 1 1.5\n 0.0 1 5 0.25\n 0.0 5 5 3.0\n"
        "10.0 1 1 1.7 0.1\n10.0 1 5 0.3 0.02\n10.0 5 5 3.1 0.4\n"
        " 5.0 1 1 1.6 0.2\n 5.0 1 5 0.28 0.03\n 5.0 5 5 3.05 0.5\n"
        " 2.0 1 1 1.55 0.05\n 2.0 1 5 0.26 0.01\n 2.0 5 5 3.01 0.1\n")
    rows = []
    for per in (10.0, 5.0, 2.0):
        rows.append(f"{per} 0.0 1 1.0 0.0 0.6 0.8")
        rows.append(f"{per} 0.0 5 2.0 0.0 -1.2 1.6")
    (tmp_path / "body.3").write_text("\n".join(rows) + "\n")
    (tmp_path / "body.hst").write_text("3 3 2.0\n3 5 0.5\n5 5 4.0\n")
    return root


def test_redimensionalisation_follows_the_wamit_rules(tmp_path):
    L = 2.0
    root = _write_small(tmp_path, L)
    omega, a, b, a_inf, a_zero = read_wamit_1(root.with_suffix(".1"), L, RHO)
    np.testing.assert_allclose(omega, 2 * np.pi / np.array([10.0, 5.0, 2.0]))
    assert a_inf[0, 0] == pytest.approx(1.5 * RHO * L**3)
    assert a_inf[0, 4] == pytest.approx(0.25 * RHO * L**4)
    assert a_inf[4, 4] == pytest.approx(3.0 * RHO * L**5)
    assert a_zero[0, 0] == pytest.approx(2.0 * RHO * L**3)
    assert b[0, 4, 4] == pytest.approx(0.4 * RHO * L**5 * omega[0])
    assert b[2, 0, 4] == pytest.approx(0.01 * RHO * L**4 * omega[2])
    w3, heading, x = read_wamit_3(root.with_suffix(".3"), L, RHO, G)
    assert heading.tolist() == [0.0]
    assert x[1, 0, 0] == pytest.approx((0.6 + 0.8j) * RHO * G * L**2)
    assert x[1, 0, 4] == pytest.approx((-1.2 + 1.6j) * RHO * G * L**3)
    c = read_wamit_hst(root.with_suffix(".hst"), L, RHO, G)
    assert c[2, 2] == pytest.approx(2.0 * RHO * G * L**2)
    assert c[2, 4] == pytest.approx(0.5 * RHO * G * L**3)
    assert c[4, 4] == pytest.approx(4.0 * RHO * G * L**4)
    db = read_wamit(root, displaced_volume=1.0, ulen=L)
    assert db.excitation.shape == (3, 1, 6)


def test_umaine_database_matches_the_platform_geometry(volturn):
    """C33 = rho g A_wp and C55 = rho g (I_wp + V z_B) from the column geometry and the
    paper's Table 1 centre of buoyancy (-13.63 m)."""
    h = volturn.hydro
    outer, centre, radius = 12.5, 10.0, 51.75
    a_wp = 3 * np.pi * outer**2 / 4 + np.pi * centre**2 / 4
    i_wp = (3 * np.pi * outer**4 / 64 + np.pi * centre**4 / 64
            + np.pi * outer**2 / 4 * radius**2 * 1.5)  # sum of y^2 over 180/60/-60 deg = 1.5 r^2
    rho_g = h.water_density * h.gravity
    assert h.hydrostatic_stiffness[2, 2] == pytest.approx(rho_g * a_wp, rel=0.015)
    assert h.hydrostatic_stiffness[4, 4] == pytest.approx(
        rho_g * (i_wp + h.displaced_volume * -13.63), rel=0.02)
    # the database holds both limits and all 37 headings
    assert h.added_mass_zero is not None and h.wave_heading.size == 37
    # infinite-frequency heave added mass of the order of the pontoon/heave-plate water
    assert 1.5e7 < h.added_mass_inf[2, 2] < 4e7


def test_missing_and_truncated_files_name_the_file(tmp_path):
    _write_small(tmp_path, 1.0)
    with pytest.raises(InputFileError, match="body.1.*not found"):
        read_wamit_1(tmp_path / "body.1x")
    lines = (tmp_path / "body.3").read_text().splitlines()
    (tmp_path / "bad.3").write_text("\n".join(lines[:-1] + ["2.0 0.0 5 2.0"]) + "\n")
    with pytest.raises(InputFileError, match="bad.3.*columns"):
        read_wamit_3(tmp_path / "bad.3")
    (tmp_path / "noinf.1").write_text("10.0 1 1 1.7 0.1\n")
    with pytest.raises(InputFileError, match="infinite-frequency"):
        read_wamit_1(tmp_path / "noinf.1")
    (tmp_path / "bad.hst").write_text("3 3 x\n")
    with pytest.raises(InputFileError, match="not numeric"):
        read_wamit_hst(tmp_path / "bad.hst")


def _umaine_root():
    from fowtsim.io.turbines import umaine_semi_dir

    return umaine_semi_dir() / "HydroData" / "IEA-15-240-RWT-UMaineSemi"


def _copy_with(tmp_path, suffix: str, edit):
    import shutil

    root = _umaine_root()
    for s in (".1", ".3", ".hst"):
        shutil.copy(root.with_suffix(s), tmp_path / f"semi{s}")
    path = tmp_path / f"semi{suffix}"
    path.write_text(edit(path.read_text()))
    return tmp_path / "semi"


@pytest.mark.parametrize("suffix, edit, match", [
    # cut at a line end: the last period has fewer DOF pairs than the others
    (".1", lambda t: "".join(t.splitlines(keepends=True)[:-3]), r"semi.1: period 1.25664 s lacks 3 of the entries"),
    # cut inside a number: it would parse as a shorter number
    (".1", lambda t: t[:-9], r"semi.1: truncated: the file ends inside a line"),
    (".3", lambda t: t[:-5], r"semi.3: truncated: the file ends inside a line"),
    (".3", lambda t: "".join(t.splitlines(keepends=True)[:-2]), r"semi.3: period .* lacks 2 of the entries"),
    # whole periods gone from the end of the .3: the excitation would be held flat above them
    (".3", lambda t: "".join(t.splitlines(keepends=True)[:-6 * 37 * 3]), r"semi.3: excitation covers .* truncated"),
    (".hst", lambda t: t.rstrip("\n")[:-3], r"semi.hst: truncated: the file ends inside a line")])
def test_a_truncated_wamit_file_is_refused(tmp_path, suffix, edit, match):
    root = _copy_with(tmp_path, suffix, edit)
    with pytest.raises(InputFileError, match=match):
        read_wamit(root, displaced_volume=20206.0)


def test_the_umaine_wamit_files_are_whole():
    db = read_wamit(_umaine_root(), displaced_volume=20206.0)
    assert db.omega.size == 100 and db.excitation.shape[1:] == (37, 6)
