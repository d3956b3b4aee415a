"""WAMIT first-order output files: ``.1`` (added mass and damping), ``.3`` (excitation)
and ``.hst`` (hydrostatic restoring), redimensionalised.

WAMIT writes non-dimensional values (WAMIT manual, section 4): with L = ULEN,

- A_ij = Abar rho L^k, B_ij = Bbar rho omega L^k, k = 3, 4, 5 for 0, 1, 2 rotational indices;
- X_i = Xbar rho g L^m per unit wave amplitude, m = 2 (forces) or 3 (moments);
- C_ij = Cbar rho g L^m, m = 2, 3, 4 for 0, 1, 2 rotational indices.

The first column is the wave period; period -1 is the zero-frequency limit and 0 the
infinite-frequency limit. Complex amplitudes keep WAMIT's e^{+i omega t} convention,
which is also the convention of :class:`fowtsim.model.platform.HydroDatabase`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fowtsim.io.errors import InputFileError, require_file
from fowtsim.model.platform import HydroDatabase

_N_ROT = np.array([0, 0, 0, 1, 1, 1])


def _numeric_rows(path: Path, min_cols: int, what: str) -> np.ndarray:
    text = path.read_text(errors="replace")
    if text.strip() and not text.endswith("\n"):
        # WAMIT ends every line; a file cut inside a line may still parse (a shortened number)
        raise InputFileError(path, "truncated: the file ends inside a line (no final line end)")
    rows = []
    for i, line in enumerate(text.splitlines()):
        tokens = line.replace("D", "E").split()
        if not tokens:
            continue
        try:
            values = [float(t) for t in tokens]
        except ValueError:
            raise InputFileError(path, f"line {i + 1} is not numeric: {line.strip()[:60]!r}") from None
        if len(values) < min_cols:
            raise InputFileError(path, f"line {i + 1} has {len(values)} columns, "
                                       f"{what} needs {min_cols}")
        rows.append(values[:7])
    if not rows:
        raise InputFileError(path, f"empty {what} file")
    width = max(len(r) for r in rows)
    return np.array([r + [np.nan] * (width - len(r)) for r in rows])


def _same_entries(path: Path, groups: dict, what: str) -> None:
    """Every group (a period, or a period and heading) lists the same entries (DOF pairs or
    modes) as the others, as WAMIT writes them for a body: a group with fewer is a file cut
    at a line end (or written incompletely)."""
    sets = {g: frozenset(v) for g, v in groups.items()}
    if not sets:
        return
    values = list(sets.values())
    common = max(set(values), key=values.count)
    for g, entries in sets.items():
        if entries != common:
            missing = sorted(common - entries)
            raise InputFileError(path, f"{what} {g} lacks {len(missing)} of the entries the others have "
                                       f"(first: {missing[:3]}): truncated or incomplete file?")


def _dof_index(path: Path, values: np.ndarray, what: str) -> np.ndarray:
    idx = values.astype(int) - 1
    if np.any(idx < 0) or np.any(idx > 5) or np.any(values != np.round(values)):
        raise InputFileError(path, f"{what} indices must be 1..6 (one body only is supported)")
    return idx


def read_wamit_hst(path: str | Path, ulen: float = 1.0, water_density: float = 1025.0,
                   gravity: float = 9.80665) -> np.ndarray:
    """The dimensional 6x6 hydrostatic restoring matrix from a WAMIT ``.hst`` file."""
    p = require_file(path, "WAMIT .hst file")
    rows = _numeric_rows(p, 3, ".hst")
    i = _dof_index(p, rows[:, 0], "row")
    j = _dof_index(p, rows[:, 1], "column")
    c = np.zeros((6, 6))
    c[i, j] = rows[:, 2] * water_density * gravity * ulen ** (2 + _N_ROT[i] + _N_ROT[j])
    return c


def read_wamit_1(path: str | Path, ulen: float = 1.0, water_density: float = 1025.0):
    """Added mass and damping from a WAMIT ``.1`` file.

    Returns ``(omega, A, B, A_inf, A_zero)``; ``A_zero`` is None when the file has no
    zero-frequency rows. A file without the infinite-frequency rows is an error: the
    Cummins equation needs A(infinity).
    """
    p = require_file(path, "WAMIT .1 file")
    rows = _numeric_rows(p, 4, ".1")
    period = rows[:, 0]
    i = _dof_index(p, rows[:, 1], "row")
    j = _dof_index(p, rows[:, 2], "column")
    scale_a = water_density * ulen ** (3 + _N_ROT[i] + _N_ROT[j])

    def limit(mask: np.ndarray) -> np.ndarray:
        a = np.zeros((6, 6))
        a[i[mask], j[mask]] = rows[mask, 3] * scale_a[mask]
        return a

    inf_mask = period == 0.0
    zero_mask = period < 0.0
    if not inf_mask.any():
        raise InputFileError(p, "no infinite-frequency (period 0) added-mass rows; "
                                "rerun WAMIT with them (the Cummins equation needs A(inf))")
    finite = period > 0.0
    if np.isnan(rows[finite, 4]).any():
        raise InputFileError(p, "finite-frequency rows need a damping column")
    pairs: dict = {}
    for t, ii, jj in zip(period[finite], i[finite], j[finite]):
        pairs.setdefault(f"{t:g} s", set()).add((int(ii) + 1, int(jj) + 1))
    _same_entries(p, pairs, "period")
    periods = np.unique(period[finite])[::-1]  # increasing frequency
    omega = 2 * np.pi / periods
    k = np.searchsorted(-periods, -period[finite])
    a = np.zeros((omega.size, 6, 6))
    b = np.zeros((omega.size, 6, 6))
    fi, fj = i[finite], j[finite]
    a[k, fi, fj] = rows[finite, 3] * scale_a[finite]
    b[k, fi, fj] = rows[finite, 4] * scale_a[finite] * omega[k]
    return omega, a, b, limit(inf_mask), (limit(zero_mask) if zero_mask.any() else None)


def read_wamit_3(path: str | Path, ulen: float = 1.0, water_density: float = 1025.0,
                 gravity: float = 9.80665):
    """Excitation per unit wave amplitude from a WAMIT ``.3`` file.

    Returns ``(omega, heading_rad, X)`` with X of shape (nw, nb, 6), complex.
    """
    p = require_file(path, "WAMIT .3 file")
    rows = _numeric_rows(p, 7, ".3")
    finite = rows[:, 0] > 0
    rows = rows[finite]
    periods = np.unique(rows[:, 0])[::-1]
    headings = np.unique(rows[:, 1])
    i = _dof_index(p, rows[:, 2], "mode")
    k = np.searchsorted(-periods, -rows[:, 0])
    h = np.searchsorted(headings, rows[:, 1])
    x = np.zeros((periods.size, headings.size, 6), complex)
    filled = np.zeros(x.shape, bool)
    x[k, h, i] = (rows[:, 5] + 1j * rows[:, 6]) * water_density * gravity * ulen ** (2 + _N_ROT[i])
    filled[k, h, i] = True
    # a whole (period, heading) pair missing, or one with fewer modes than the others,
    # means a truncated file
    if not filled.any(axis=2).all():
        raise InputFileError(p, "excitation missing for some (period, heading) pairs: truncated file?")
    modes: dict = {}
    for t, b, m in zip(rows[:, 0], rows[:, 1], i):
        modes.setdefault(f"{t:g} s, heading {b:g} deg", set()).add(int(m) + 1)
    _same_entries(p, modes, "period")
    return 2 * np.pi / periods, np.deg2rad(headings), x


def read_wamit(root: str | Path, *, displaced_volume: float, center_of_buoyancy=(0.0, 0.0, 0.0),
               ulen: float = 1.0, water_density: float = 1025.0, gravity: float = 9.80665,
               water_depth: float = np.inf) -> HydroDatabase:
    """A :class:`HydroDatabase` from ``root.1``, ``root.3`` and ``root.hst``.

    The volume and centre of buoyancy are not in these files (WAMIT prints them in its
    ``.out`` file); OpenFAST takes them from HydroDyn's PtfmVol0 and PtfmCOB, and so
    does :func:`fowtsim.io.openfast.load_openfast_platform`.
    """
    root = Path(root)
    omega, a, b, a_inf, a_zero = read_wamit_1(root.with_suffix(".1"), ulen, water_density)
    omega_x, heading, x = read_wamit_3(root.with_suffix(".3"), ulen, water_density, gravity)
    span = omega_x.min() * (1 - 1e-6), omega_x.max() * (1 + 1e-6)
    if omega.min() < span[0] or omega.max() > span[1]:
        # np.interp would hold the end values flat outside: refuse, a .3 cut short shows here
        raise InputFileError(root.with_suffix(".3"), f"excitation covers {omega_x.min():.4g}-{omega_x.max():.4g} "
                                                     f"rad/s, the radiation ({root.with_suffix('.1').name}) "
                                                     f"{omega.min():.4g}-{omega.max():.4g} rad/s: truncated file?")
    if omega_x.size != omega.size or not np.allclose(omega_x, omega, rtol=1e-6):
        # Interpolate the excitation onto the radiation frequencies.
        re = np.stack([np.stack([np.interp(omega, omega_x, x[:, hb, d].real) for d in range(6)], -1)
                       for hb in range(heading.size)], 1)
        im = np.stack([np.stack([np.interp(omega, omega_x, x[:, hb, d].imag) for d in range(6)], -1)
                       for hb in range(heading.size)], 1)
        x = re + 1j * im
    c = read_wamit_hst(root.with_suffix(".hst"), ulen, water_density, gravity)
    return HydroDatabase(
        omega=omega, added_mass=a, radiation_damping=b, added_mass_inf=a_inf,
        added_mass_zero=a_zero, wave_heading=heading, excitation=x, hydrostatic_stiffness=c,
        displaced_volume=displaced_volume, center_of_buoyancy=np.asarray(center_of_buoyancy, float),
        water_density=water_density, gravity=gravity, water_depth=water_depth, source=str(root),
    )


def read_wamit_gdf(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Low-order WAMIT geometry (``.gdf``): quadrilateral panels, mirrored for ISX/ISY.

    Returns ``(hull, lid)``, panels of shape (n, 4, 3) [m]. Panels lying on the
    still-water plane (z = 0) are the interior free surface that WAMIT's
    irregular-frequency removal uses; they are returned apart as the lid.
    A trailing panel number on a vertex line and a final ``NPAND`` line are allowed.
    """
    p = require_file(path, "WAMIT .gdf file")
    lines = [ln for ln in p.read_text(errors="replace").splitlines() if ln.strip()]
    try:
        ulen = float(lines[1].split()[0])
        isx, isy = (int(float(v)) for v in lines[2].split()[:2])
        n_panels = int(float(lines[3].split()[0]))
    except (IndexError, ValueError):
        raise InputFileError(p, "header must give ULEN GRAV, ISX ISY and the number of panels") from None
    coords = []
    for ln in lines[4:]:
        tokens = ln.split()
        if len(tokens) < 3:
            break
        try:
            coords.append([float(t) for t in tokens[:3]])
        except ValueError:
            raise InputFileError(p, f"vertex line is not numeric: {ln.strip()[:60]!r}") from None
    if len(coords) < 4 * n_panels:
        raise InputFileError(p, f"{n_panels} panels announced, {len(coords) // 4} found: truncated file?")
    panels = np.array(coords[: 4 * n_panels]).reshape(n_panels, 4, 3) * ulen
    for flag, axis in ((isx, 0), (isy, 1)):
        if flag:
            mirror = panels[:, ::-1, :].copy()  # reversed vertex order keeps the normals outward
            mirror[:, :, axis] *= -1.0
            panels = np.concatenate([panels, mirror])
    on_plane = np.all(np.abs(panels[:, :, 2]) < 1e-6 * max(1.0, np.abs(panels).max()), axis=1)
    return panels[~on_plane], panels[on_plane]
