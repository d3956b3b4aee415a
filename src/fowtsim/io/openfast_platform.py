"""The floating system of an OpenFAST deck: masses (ElastoDyn), hydrodynamics (HydroDyn
and its WAMIT files) and mooring (MoorDyn).

The system mass of Eq. (1) sums the platform, the tower (distributed mass of the
ElastoDyn tower file), the yaw bearing, the nacelle, the hub and the blades (their mass
distribution, coned, three at 120 deg) into one rigid body.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from fowtsim.io.errors import InputFileError
from fowtsim.io.moordyn_input import read_moordyn_input
from fowtsim.io.openfast import KeyValueFile, load_openfast_turbine
from fowtsim.io.wamit import read_wamit
from fowtsim.model.platform import HydroDatabase, Member, Platform, RigidBodyMass
from fowtsim.model.turbine import Turbine


def _tower_masses(ed: KeyValueFile) -> tuple[np.ndarray, np.ndarray]:
    tower = KeyValueFile(ed.path_of("TwrFile"), "ElastoDyn tower file")
    n = tower.int("NTwInpSt")
    rows = tower.table_after("AdjSSSt", n, 3, 2)  # section line, column names, units
    base, top = ed.float("TowerBsHt"), ed.float("TowerHt")
    z_nodes = base + rows[:, 0] * (top - base)
    density = rows[:, 1] * tower.float("AdjTwMa", default=1.0)
    # strips between nodes, mass at their centroid
    z_mid = 0.5 * (z_nodes[1:] + z_nodes[:-1])
    dm = 0.5 * (density[1:] + density[:-1]) * np.diff(z_nodes)
    return dm, np.column_stack([np.zeros_like(z_mid), np.zeros_like(z_mid), z_mid])


def _rotor_masses(turbine: Turbine) -> tuple[np.ndarray, np.ndarray]:
    rotor = turbine.rotor
    blade = rotor.blade
    if blade.mass_span.size < 2:
        return np.zeros(0), np.zeros((0, 3))
    s = blade.mass_span
    seg = np.diff(s)
    dm = 0.5 * (blade.mass_density[1:] + blade.mass_density[:-1]) * seg
    radius = rotor.hub_radius + 0.5 * (s[1:] + s[:-1])
    apex = np.array([rotor.apex_offset[0], 0.0, rotor.tower_top_height + rotor.apex_offset[1]])
    # shaft frame: x_s downwind along the shaft, tilted nose-up by shaft_tilt
    ct, st = np.cos(rotor.shaft_tilt), np.sin(rotor.shaft_tilt)
    x_s, y_s, z_s = np.array([ct, 0.0, -st]), np.array([0.0, 1.0, 0.0]), np.array([st, 0.0, ct])
    masses, points = [], []
    for k in range(rotor.n_blades):
        psi = 2 * np.pi * k / rotor.n_blades
        radial = np.cos(psi) * z_s + np.sin(psi) * y_s
        pts = (apex + np.outer(-radius * np.sin(rotor.cone_angle), x_s)
               + np.outer(radius * np.cos(rotor.cone_angle), radial))
        masses.append(dm)
        points.append(pts)
    return np.concatenate(masses), np.vstack(points)


def read_elastodyn_system_mass(fst_path: str | Path, turbine: Turbine | None = None) -> RigidBodyMass:
    """The rigid floating system (platform + tower + RNA) of an OpenFAST deck."""
    fst = KeyValueFile(fst_path, "OpenFAST input file")
    ed = KeyValueFile(fst.path_of("EDFile"), "ElastoDyn file")
    turbine = turbine or load_openfast_turbine(fst.path)
    rotor = turbine.rotor
    tower_top = ed.float("TowerHt")
    apex = np.array([rotor.apex_offset[0], 0.0, tower_top + rotor.apex_offset[1]])

    masses, points, own = [], [], []

    def add(m, p, inertia=None):
        masses.append(m)
        points.append(np.asarray(p, float))
        own.append(np.zeros((3, 3)) if inertia is None else inertia)

    add(ed.float("PtfmMass"), [ed.float("PtfmCMxt"), ed.float("PtfmCMyt"), ed.float("PtfmCMzt")],
        np.array([[ed.float("PtfmRIner"), 0, 0], [0, ed.float("PtfmPIner"), 0],
                  [0, 0, ed.float("PtfmYIner")]], float))
    for m, p in zip(*_tower_masses(ed)):
        add(m, p)
    add(ed.float("YawBrMass"), [0.0, 0.0, tower_top])
    nac_cm = np.array([ed.float("NacCMxn"), ed.float("NacCMyn"), tower_top + ed.float("NacCMzn")])
    nac_mass = ed.float("NacMass")
    # NacYIner is about the yaw (tower) axis; about the nacelle CM it is smaller.
    nac_izz = ed.float("NacYIner") - nac_mass * (nac_cm[0] ** 2 + nac_cm[1] ** 2)
    add(nac_mass, nac_cm, np.diag([0.0, 0.0, max(nac_izz, 0.0)]))
    hub_axis = np.array([np.cos(rotor.shaft_tilt), 0.0, -np.sin(rotor.shaft_tilt)])
    add(ed.float("HubMass"), apex + ed.float("HubCM") * hub_axis,
        ed.float("HubIner") * np.outer(hub_axis, hub_axis))
    for m, p in zip(*_rotor_masses(turbine)):
        add(m, p)
    own_arr = np.array(own)
    # point masses with no own inertia would make a singular tensor only if all were
    # collinear; the platform inertia keeps it positive definite.
    return RigidBodyMass.from_point_masses(np.array(masses), np.array(points), own_arr,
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
