"""Built-in floating platforms and the entry point that loads one by name or path.

``VolturnUS-S``: the IEA-15-240-RWT-UMaineSemi OpenFAST deck from the rosco package
(system masses from ElastoDyn, WAMIT database via HydroDyn, MoorDyn lines) with the
Morison members of windIO's IEA-15-240-RWT_VolturnUS-S.yaml (4 columns, 3 pontoons
below water; the 3 upper braces sit above it).

windIO gives the lower pontoons as circles of D = 9.6148 m; the platform has rectangular
pontoons, 12.5 m wide and 7 m high (Allen et al. 2020, NREL/TP-5000-76773, and the
WAMIT mesh shipped with the deck, whose pontoon panels span y = +-6.25 m, z = -20..-13 m).
The built-in uses that rectangle, with windIO's axis, ends and drag coefficient.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fowtsim.io.errors import InputFileError
from fowtsim.io.turbines import umaine_semi_dir, windio_example
from fowtsim.model.platform import Member, Platform, RigidBodyMass

DEFAULT_PLATFORM = "VolturnUS-S"
_VOLTURN_WINDIO = "IEA-15-240-RWT_VolturnUS-S.yaml"
PONTOON_WIDTH, PONTOON_HEIGHT = 12.5, 7.0  # Allen et al. (2020), Table 2-1

# Paper Table 1: the system of the 1:70 experiment (Ransley et al. 2022), CoM on the axis.
TABLE1_MASS = 2.0093e7
TABLE1_PITCH_INERTIA = 4.4841e10
TABLE1_COM_Z = -1.67
TABLE1_COB_Z = -13.63
TABLE1_DISPLACEMENT = 20206.0


def builtin_platforms() -> dict[str, str]:
    return {DEFAULT_PLATFORM: "IEA 15 MW on the UMaine VolturnUS-S: OpenFAST deck (rosco package) "
                              "+ windIO members (windIO package)"}


def paper_table1_mass(platform: Platform) -> RigidBodyMass:
    """The paper's Table 1 mass properties; yaw inertia (not in the table) from ``platform``."""
    yaw = platform.mass.inertia_cm[2, 2]
    return RigidBodyMass(mass=TABLE1_MASS, center_of_mass=np.array([0.0, 0.0, TABLE1_COM_Z]),
                         inertia_cm=np.diag([TABLE1_PITCH_INERTIA, TABLE1_PITCH_INERTIA, yaw]),
                         source="paper Table 1 (yaw inertia from the deck)")


def load_platform(name_or_path: str | Path = DEFAULT_PLATFORM, members_from: str | Path | None = None) -> Platform:
    """A built-in platform by name, or an OpenFAST deck (``.fst``) with optional windIO
    members (``members_from``)."""
    from fowtsim.io.openfast_platform import load_openfast_platform
    from fowtsim.io.windio import read_windio_platform_members

    key = str(name_or_path)
    if key == DEFAULT_PLATFORM:
        members = tuple(
            Member.rectangular(m.name, m.end_a, m.end_b, PONTOON_WIDTH, PONTOON_HEIGHT,
                               m.drag_coefficient, m.added_mass_coefficient)
            if m.name.startswith("Y_pontoon_lower") else m
            for m in read_windio_platform_members(windio_example(_VOLTURN_WINDIO)))
        return load_openfast_platform(umaine_semi_dir() / "IEA-15-240-RWT-UMaineSemi.fst",
                                      members=members, name=DEFAULT_PLATFORM)
    path = Path(key)
    if path.suffix.lower() == ".fst":
        members = read_windio_platform_members(members_from) if members_from else ()
        return load_openfast_platform(path, members=members)
    raise InputFileError(None, f"unknown platform {key!r}: give {DEFAULT_PLATFORM} or an OpenFAST .fst file")
