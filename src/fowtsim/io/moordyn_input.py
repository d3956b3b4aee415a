"""MoorDyn input files (v1 and v2 layouts): line types, points and lines.

Only what the quasi-static and dynamic models need is read: line type diameter,
mass, EA; fixed (anchor) and vessel (fairlead) points; lines between them. The
dynamic model (:mod:`fowtsim.mooring.moordyn_bridge`) writes its own coupled-body v2
file from the same :class:`MooringSystem`.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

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


# the most a line may start stretched (straight distance over unstretched length, minus
# one): taut (TLP) lines work at a fraction of a per cent; steel breaks near 1-2 %
MAX_PRESTRAIN = 0.01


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
        length = _float(p, row[4], "UnstrLen")
        if not length > 0:
            raise InputFileError(p, f"line {row[0]}: the unstretched length must be positive, got {length:g} m",
                                 "UnstrLen")
        span = float(np.linalg.norm(np.subtract(fixed[0][1], vessel[0][1])))
        if span > (1.0 + MAX_PRESTRAIN) * length:
            ea = types[row[1]].axial_stiffness
            raise InputFileError(p, f"line {row[0]}: the unstretched length {length:g} m is shorter than the straight "
                                    f"anchor-fairlead distance {span:g} m of the platform at rest: the line would "
                                    f"start stretched by {100 * (span / length - 1):.1f} % ({ea * (span / length - 1) / 1e6:.3g} "
                                    f"MN at EA {ea:.3g} N), beyond what a mooring line bears", "UnstrLen")
        lines.append(MooringLine(anchor=fixed[0][1], fairlead=vessel[0][1], unstretched_length=length,
                                 line_type=types[row[1]]))
    return MooringSystem(lines=tuple(lines), water_depth=float(depth), source=str(p))
