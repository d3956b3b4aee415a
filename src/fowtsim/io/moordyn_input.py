"""MoorDyn input files (v1 and v2 layouts): line types, points and lines.

Only what the quasi-static and dynamic models need is read: line type diameter,
mass, EA; fixed (anchor) and vessel (fairlead) points; lines between them. The file
itself is handed unchanged to the ``moordyn`` package for the dynamic model.
"""

from __future__ import annotations

from pathlib import Path

from fowtsim.io.errors import InputFileError, require_file
from fowtsim.model.platform import MooringLine, MooringLineType, MooringSystem


def _sections(path: Path) -> dict[str, list[list[str]]]:
    sections: dict[str, list[list[str]]] = {}
    current = None
    for line in path.read_text(errors="replace").splitlines():
        stripped = line.strip()
        if stripped.startswith("---"):
            name = stripped.strip("-").strip().upper()
            current = name
            sections.setdefault(current, [])
            continue
        if current is not None and stripped:
            sections[current].append(stripped.split())
    return sections


def _table(path: Path, sections: dict, names: tuple[str, ...], n_cols: int) -> list[list[str]]:
    for name in names:
        for key, rows in sections.items():
            if key.startswith(name):
                # two header lines (names and units), then data rows
                data = [r for r in rows[2:] if len(r) >= n_cols]
                if not data:
                    raise InputFileError(path, f"section {key} has no rows of {n_cols} columns")
                return data
    raise InputFileError(path, f"no section named {' or '.join(names)}")


def _float(path: Path, token: str, what: str) -> float:
    try:
        return float(token)
    except ValueError:
        raise InputFileError(path, f"expected a number for {what}, got {token!r}") from None


def read_moordyn_input(path: str | Path, water_depth: float | None = None) -> MooringSystem:
    """The mooring system of a MoorDyn input file.

    Vessel points become fairleads in the body frame; fixed points are anchors. The
    water depth is the ``WtrDpth`` option when present, else ``water_depth``, else the
    depth of the deepest anchor (as MoorDyn itself does).
    """
    p = require_file(path, "MoorDyn input file")
    sections = _sections(p)
    types = {}
    for row in _table(p, sections, ("LINE TYPES", "LINE DICTIONARY"), 5):
        types[row[0]] = MooringLineType(
            name=row[0], diameter=_float(p, row[1], "Diam"), mass_per_length=_float(p, row[2], "MassDen"),
            axial_stiffness=_float(p, row[3], "EA"),
        )
    points = {}
    for row in _table(p, sections, ("POINTS", "CONNECTION PROPERTIES", "NODE PROPERTIES"), 5):
        kind = row[1].lower()
        xyz = tuple(_float(p, v, "point position") for v in row[2:5])
        points[row[0]] = (kind, xyz)
    options = {r[1]: r[0] for r in sections.get("SOLVER OPTIONS", []) + sections.get("OPTIONS", [])
               if len(r) >= 2}
    depth = water_depth
    if "WtrDpth" in options:
        depth = _float(p, options["WtrDpth"], "WtrDpth")
    if depth is None:
        depth = -min(xyz[2] for kind, xyz in points.values() if kind in ("fixed", "anchor"))
    lines = []
    for row in _table(p, sections, ("LINES", "LINE PROPERTIES"), 5):
        if row[1] not in types:
            raise InputFileError(p, f"line {row[0]} uses unknown line type {row[1]!r}")
        ends = []
        for ref in row[2:4]:
            if ref not in points:
                raise InputFileError(p, f"line {row[0]} attaches to unknown point {ref!r}")
            ends.append(points[ref])
        fixed = [e for e in ends if e[0] in ("fixed", "anchor")]
        vessel = [e for e in ends if e[0] in ("vessel", "coupled") or e[0].startswith("body")]
        if len(fixed) != 1 or len(vessel) != 1:
            raise InputFileError(p, f"line {row[0]} must join one fixed and one vessel point "
                                    f"(got {[e[0] for e in ends]})")
        lines.append(MooringLine(anchor=fixed[0][1], fairlead=vessel[0][1],
                                 unstretched_length=_float(p, row[4], "UnstrLen"),
                                 line_type=types[row[1]]))
    return MooringSystem(lines=tuple(lines), water_depth=float(depth), source=str(p))


def write_moordyn_coupled_body(system: MooringSystem, path: str | Path, *, dt_mooring: float = 0.001,
                               n_segments: int = 50, line_drag=(2.0, 0.4), line_added_mass=(0.82, 0.27),
                               seabed_stiffness: float = 3.0e6, seabed_damping: float = 3.0e5) -> Path:
    """Write a MoorDyn v2 file with the fairleads on one coupled 6-DOF body.

    MoorDyn then returns the six mooring loads about the body reference point for a
    given pose, which is how :mod:`fowtsim.mooring.moordyn_bridge` couples it.
    """
    path = Path(path)
    types = {}
    for line in system.lines:
        types.setdefault(line.line_type.name, line.line_type)
    out = ["--------------------- MoorDyn Input File ------------------------------------",
           "written by fowtsim: fairleads on one coupled body",
           "----------------------- LINE TYPES ------------------------------------------",
           "TypeName Diam Mass/m EA BA/-zeta EI Cd Ca CdAx CaAx",
           "(-) (m) (kg/m) (N) (N-s/-) (-) (-) (-) (-) (-)"]
    for t in types.values():
        out.append(f"{t.name} {t.diameter:.6g} {t.mass_per_length:.6g} {t.axial_stiffness:.6g} -1.0 0 "
                   f"{line_drag[0]} {line_added_mass[0]} {line_drag[1]} {line_added_mass[1]}")
    out += ["---------------------- BODIES -----------------------------------------------",
            "ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG* I* Volume CdA* Ca*",
            "(#) (-) (m) (m) (m) (deg) (deg) (deg) (kg) (m) (kg-m^2) (m^3) (m^2) (-)",
            "1 coupled 0 0 0 0 0 0 0 0 0 0 0 0",
            "---------------------- POINTS -----------------------------------------------",
            "ID Attachment X Y Z Mass Volume CdA Ca",
            "(#) (-) (m) (m) (m) (kg) (m^3) (m^2) (-)"]
    for k, line in enumerate(system.lines):
        ax, ay, az = line.anchor
        fx, fy, fz = line.fairlead
        out.append(f"{2 * k + 1} Fixed {ax:.6f} {ay:.6f} {az:.6f} 0 0 0 0")
        out.append(f"{2 * k + 2} Body1 {fx:.6f} {fy:.6f} {fz:.6f} 0 0 0 0")
    out += ["---------------------- LINES ------------------------------------------------",
            "ID LineType AttachA AttachB UnstrLen NumSegs LineOutputs",
            "(#) (name) (#) (#) (m) (-) (-)"]
    for k, line in enumerate(system.lines):
        out.append(f"{k + 1} {line.line_type.name} {2 * k + 1} {2 * k + 2} "
                   f"{line.unstretched_length:.6f} {n_segments} -")
    out += ["---------------------- OPTIONS ----------------------------------------------",
            f"{dt_mooring} dtM", f"{seabed_stiffness} kbot", f"{seabed_damping} cbot",
            f"{system.water_depth} WtrDpth", "1.0 dtIC", "60.0 TmaxIC", "4.0 CdScaleIC",
            "0.001 threshIC",
            "---------------------- OUTPUTS ----------------------------------------------",
            *[f"FairTen{k + 1}" for k in range(len(system.lines))],
            "END", "------------------------- need this line -------------------------------------", ""]
    path.write_text("\n".join(out))
    return path

