"""The floating system of an OpenFAST deck: masses (ElastoDyn), hydrodynamics (HydroDyn
and its WAMIT files) and mooring (MoorDyn).

The system mass of Eq. (1) sums the platform and the turbine's structure
(:func:`fowtsim.io.openfast.read_elastodyn_structure`: the tower, the yaw bearing, the
nacelle, the hub and the blades) into one rigid body.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fowtsim.io.errors import InputFileError
from fowtsim.io.moordyn_input import read_moordyn_input
from fowtsim.io.openfast import KeyValueFile, load_openfast_turbine, read_elastodyn_structure
from fowtsim.io.wamit import read_wamit
from fowtsim.model.platform import HydroDatabase, Member, Platform, RigidBodyMass
from fowtsim.model.structure import PointMasses
from fowtsim.model.turbine import Turbine


def read_elastodyn_system_mass(fst_path: str | Path, turbine: Turbine | None = None) -> RigidBodyMass:
    """The rigid floating system (platform + tower + RNA) of an OpenFAST deck."""
    fst = KeyValueFile(fst_path, "OpenFAST input file")
    ed = KeyValueFile(fst.path_of("EDFile"), "ElastoDyn file")
    turbine = turbine or load_openfast_turbine(fst.path)
    structure = turbine.structure if turbine.structure is not None else read_elastodyn_structure(ed, turbine)
    platform = PointMasses(np.array([ed.float("PtfmMass")]),
                           np.array([[ed.float("PtfmCMxt"), ed.float("PtfmCMyt"), ed.float("PtfmCMzt")]]),
                           np.array([np.diag([ed.float("PtfmRIner"), ed.float("PtfmPIner"), ed.float("PtfmYIner")])]))
    system = platform + structure.above_tower_base
    # point masses with no own inertia would make a singular tensor only if all were
    # collinear; the platform inertia keeps it positive definite.
    return RigidBodyMass.from_point_masses(system.mass, system.position, system.inertia,
                                           source=f"ElastoDyn {ed.path.name}")


def read_hydrodyn(fst_path: str | Path) -> tuple[HydroDatabase, dict[str, np.ndarray]]:
    """The WAMIT database HydroDyn points to, and HydroDyn's additional matrices."""
    fst = KeyValueFile(fst_path, "OpenFAST input file")
    hd = KeyValueFile(fst.path_of("HydroFile"), "HydroDyn file")
    if hd.int("PotMod") != 1:
        raise InputFileError(hd.path, "only PotMod = 1 (WAMIT files) is supported", "PotMod")
    if hd.int("NBody") != 1:
        raise InputFileError(hd.path, "only one WAMIT body is supported", "NBody")
    rho = fst.float("WtrDens")
    g = fst.float("Gravity")
    depth = fst.float("WtrDpth")
    hydro = read_wamit(
        hd.path_of("PotFile"), displaced_volume=hd.float("PtfmVol0"),
        center_of_buoyancy=(hd.float("PtfmCOBxt"), hd.float("PtfmCOByt"), 0.0),
        ulen=hd.float("WAMITULEN"), water_density=rho, gravity=g, water_depth=depth,
    )
    extra = {
        "additional_preload": hd.matrix("AddF0", 6, 1)[:, 0],
        "additional_stiffness": hd.matrix("AddCLin", 6, 6),
        "additional_linear_damping": hd.matrix("AddBLin", 6, 6),
        "additional_quadratic_damping": hd.matrix("AddBQuad", 6, 6),
    }
    return hydro, extra


def load_openfast_platform(fst_path: str | Path, members: tuple[Member, ...] = (),
                           name: str | None = None, draft: float | None = None) -> Platform:
    """A :class:`Platform` from an OpenFAST deck (ElastoDyn, HydroDyn + WAMIT, MoorDyn).

    HydroDyn decks of potential-flow platforms often carry no Morison members (the
    UMaineSemi deck has none and uses ``AddBQuad`` instead); pass ``members`` (e.g. from
    :func:`fowtsim.io.windio.read_windio_platform_members`) for member drag. ``draft``
    (used to check a case's water depth) defaults to the deepest member end.
    """
    fst = KeyValueFile(fst_path, "OpenFAST input file")
    hydro, extra = read_hydrodyn(fst.path)
    mooring = None
    if fst.int("CompMooring") == 3:
        mooring = read_moordyn_input(fst.path_of("MooringFile"), water_depth=fst.float("WtrDpth"))
    elif fst.int("CompMooring") != 0:
        raise InputFileError(fst.path, "only MoorDyn (3) or no mooring (0) is supported", "CompMooring")
    if draft is None:
        # the deepest member end; a deck without members says nothing about its draft
        # (HydroDyn needs none with WAMIT data), so only a positive placeholder is set
        depths = [-z for m in members for z in (m.end_a[2], m.end_b[2])]
        draft = max(depths) if depths and max(depths) > 0 else 1.0
    return Platform(
        name=name or fst.path.stem, mass=read_elastodyn_system_mass(fst.path), hydro=hydro,
        members=members, mooring=mooring, water_depth=fst.float("WtrDpth"), draft=draft,
        source=fst.path, **extra,
    )
