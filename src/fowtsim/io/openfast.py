"""Readers for the OpenFAST input files fowtsim needs.

The OpenFAST text formats put one value per line as ``VALUE  KEY  - description``;
tables follow a header of column names and units. Only what the turbine model needs
is read: ElastoDyn (geometry, masses, inertias), the ElastoDyn blade file (mass
distribution), AeroDyn15 (blade and polar files), the AirfoilInfo polar files,
ServoDyn (generator efficiency, DISCON file) and ROSCO's DISCON.IN (rated values and
limits).
"""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

from fowtsim.io.errors import InputFileError, require_file
from fowtsim.model.rotor import Airfoil, Blade, Rotor
from fowtsim.model.structure import PointMasses, TurbineStructure
from fowtsim.model.turbine import Drivetrain, OperatingLimits, Turbine

_KEY = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\(\d+\))?$")


class KeyValueFile:
    """The ``VALUE KEY`` lines of an OpenFAST-style input file, with careful look-ups."""

    def __init__(self, path: str | Path, what: str):
        self.path = require_file(path, what)
        self.lines = self.path.read_text(errors="replace").splitlines()
        self.values: dict[str, str] = {}
        self.line_of: dict[str, int] = {}
        for i, line in enumerate(self.lines):
            tokens = _split(line)
            # ROSCO's DISCON.IN writes "VALUE ! KEY - description"
            if len(tokens) >= 3 and tokens[1] == "!":
                del tokens[1]
            if len(tokens) >= 2 and _KEY.match(tokens[1]) and tokens[1] not in self.values:
                self.values[tokens[1]] = tokens[0]
                self.line_of[tokens[1]] = i

    def _raw(self, key: str) -> str:
        try:
            return self.values[key]
        except KeyError:
            raise InputFileError(self.path, "required key is missing", key) from None

    def str(self, key: str) -> str:
        return self._raw(key).strip('"').strip("'")

    def float(self, key: str, default: float | None = None) -> float:
        if default is not None and (key not in self.values or _is_default(self.values[key])):
            return default
        raw = self._raw(key)
        try:
            return float(raw.replace("D", "E").replace("d", "e"))
        except ValueError:
            raise InputFileError(self.path, f"expected a number, got {raw!r}", key) from None

    def int(self, key: str) -> int:
        value = self.float(key)
        if value != int(value):
            raise InputFileError(self.path, f"expected an integer, got {value}", key)
        return int(value)

    def path_of(self, key: str) -> Path:
        """A file name given under ``key``, resolved relative to this file."""
        return (self.path.parent / self.str(key)).resolve()

    def matrix(self, key: str, n_rows: int, n_cols: int) -> np.ndarray:
        """A matrix written as ``n_rows`` lines of ``n_cols`` numbers, the first line
        ending with ``key`` (HydroDyn's AddF0, AddCLin, AddBLin, AddBQuad)."""
        for i, line in enumerate(self.lines):
            tokens = _split(line)
            if len(tokens) > n_cols and tokens[n_cols] == key:
                rows = [tokens[:n_cols]] + [_split(x)[:n_cols] for x in self.lines[i + 1:i + n_rows]]
                try:
                    out = np.array([[float(t) for t in r] for r in rows])
                except ValueError:
                    out = None
                if out is None or out.shape != (n_rows, n_cols):
                    raise InputFileError(self.path, f"expected {n_rows} rows of {n_cols} numbers", key)
                return out
        raise InputFileError(self.path, "required key is missing", key)

    def table_after(self, key: str, n_rows: int, header_lines: int, n_cols: int) -> np.ndarray:
        """The ``n_rows`` numeric rows starting ``header_lines`` after ``key``.

        Comment lines (``!``) and blank lines are skipped. Every row must hold at least
        ``n_cols`` numbers; the result has as many columns as the narrowest row.
        """
        start = self.line_of.get(key)
        if start is None:
            raise InputFileError(self.path, "required key is missing", key)
        rows: list[list[float]] = []
        i = start + 1 + header_lines
        while len(rows) < n_rows and i < len(self.lines):
            tokens = _split(self.lines[i])
            i += 1
            if not tokens or tokens[0].startswith("!"):
                continue
            try:
                rows.append([float(t) for t in tokens if not t.startswith("!")])
            except ValueError:
                break
        if len(rows) < n_rows or any(len(r) < n_cols for r in rows):
            raise InputFileError(
                self.path, f"table expected {n_rows} rows of {n_cols} numbers, found {len(rows)}", key
            )
        width = min(len(r) for r in rows)
        return np.array([r[:width] for r in rows])


def _split(line: str) -> list[str]:
    return line.replace(",", " ").split()


def _is_default(raw: str) -> bool:
    return raw.strip('"').lower() == "default"


def read_airfoil_polar(path: str | Path, name: str | None = None) -> Airfoil:
    """First table of an AirfoilInfo (AeroDyn15) polar file.

    Only the first table is read: the IEA-15-240-RWT files hold one Reynolds number.
    """
    f = KeyValueFile(path, "airfoil polar file")
    n_alpha = f.int("NumAlf")
    if n_alpha < 2:
        raise InputFileError(f.path, f"a polar needs at least 2 points, NumAlf is {n_alpha}", "NumAlf")
    table = f.table_after("NumAlf", n_alpha, 0, 3)
    cm = table[:, 3] if table.shape[1] >= 4 else None
    reynolds = f.float("Re", default=float("nan"))
    try:
        return Airfoil(
            name=name or f.path.stem,
            alpha_deg=table[:, 0],
            cl=table[:, 1],
            cd=table[:, 2],
            cm=cm,
            reynolds=None if np.isnan(reynolds) else reynolds * 1e6,
        )
    except ValueError as exc:
        raise InputFileError(f.path, str(exc)) from None


def read_aerodyn_blade(path: str | Path) -> np.ndarray:
    """AeroDyn15 blade table: columns BlSpn, BlCrvAC, BlSwpAC, BlCrvAng, BlTwist, BlChord, BlAFID."""
    f = KeyValueFile(path, "AeroDyn blade file")
    n = f.int("NumBlNds")
    return f.table_after("NumBlNds", n, 2, 7)


def read_elastodyn_blade_mass(path: str | Path) -> tuple[np.ndarray, np.ndarray]:
    """Blade fraction and mass per length [kg/m] from an ElastoDyn blade file."""
    f = KeyValueFile(path, "ElastoDyn blade file")
    n = f.int("NBlInpSt")
    # the distributed-properties table follows the AdjEdSt line and a section separator
    table = f.table_after("AdjEdSt", n, 3, 3)
    return table[:, 0], table[:, 2] * f.float("AdjBlMs", default=1.0)


def _afnames(f: KeyValueFile) -> list[Path]:
    n = f.int("NumAFfiles")
    start = f.line_of["AFNames"]
    names = []
    for line in f.lines[start : start + n]:
        tokens = line.split()
        if not tokens:
            break
        names.append((f.path.parent / tokens[0].strip('"')).resolve())
    if len(names) != n:
        raise InputFileError(f.path, f"expected {n} airfoil file names, found {len(names)}", "AFNames")
    return names


def check_discon(path: str | Path) -> KeyValueFile:
    """A ROSCO DISCON.IN whose values fowtsim and ROSCO rely on are usable: positive rated
    power, speed, torque, rates and gearbox ratio, an efficiency within 0-100 %, the
    minimum pitch below the maximum, the minimum generator speed below the reference
    speed, the maximum torque not below the rated one. Raises InputFileError naming the
    file, the key and the value."""
    f = KeyValueFile(path, "DISCON.IN")
    for key in ("VS_RtPwr", "PC_RefSpd", "VS_RtTq", "VS_MaxTq", "PC_MaxRat", "VS_MaxRat", "VS_TSRopt"):
        if not f.float(key) > 0:
            raise InputFileError(f.path, f"must be positive, got {f.float(key):g}", key)
    if not f.float("WE_GearboxRatio", default=1.0) > 0:
        raise InputFileError(f.path, "must be positive", "WE_GearboxRatio")
    if not 0 < f.float("VS_GenEff") <= 100:
        raise InputFileError(f.path, f"generator efficiency in percent must be within 0-100, got {f.float('VS_GenEff'):g}",
                             "VS_GenEff")
    if "PC_MaxPit" in f.values and not f.float("PC_MinPit") < f.float("PC_MaxPit"):
        raise InputFileError(f.path, f"the minimum pitch {f.float('PC_MinPit'):g} rad is not below PC_MaxPit "
                                     f"{f.float('PC_MaxPit'):g} rad (reversed limits?)", "PC_MinPit")
    if not 0 <= f.float("VS_MinOMSpd") < f.float("PC_RefSpd"):
        raise InputFileError(f.path, f"the minimum generator speed {f.float('VS_MinOMSpd'):g} rad/s is not within "
                                     f"0 and PC_RefSpd {f.float('PC_RefSpd'):g} rad/s", "VS_MinOMSpd")
    if f.float("VS_MaxTq") < f.float("VS_RtTq"):
        raise InputFileError(f.path, f"the maximum torque {f.float('VS_MaxTq'):g} N m is below VS_RtTq "
                                     f"{f.float('VS_RtTq'):g} N m", "VS_MaxTq")
    return f


def read_discon_limits(path: str | Path) -> tuple[OperatingLimits, float]:
    """Rated values and actuator limits from a ROSCO DISCON.IN (checked by
    :func:`check_discon`); also the generator efficiency."""
    f = check_discon(path)
    gear = f.float("WE_GearboxRatio", default=1.0)
    efficiency = f.float("VS_GenEff") / 100.0
    limits = OperatingLimits(
        rated_power=f.float("VS_RtPwr"),
        rated_rotor_speed=f.float("PC_RefSpd") / gear,
        min_rotor_speed=f.float("VS_MinOMSpd") / gear,
        optimal_tsr=f.float("VS_TSRopt"),
        rated_generator_torque=f.float("VS_RtTq") * gear,
        max_generator_torque=f.float("VS_MaxTq") * gear,
        min_pitch=f.float("PC_MinPit"),
        max_pitch=np.deg2rad(25.0),
        max_pitch_rate=f.float("PC_MaxRat"),
        max_torque_rate=f.float("VS_MaxRat") * gear,
    )
    return limits, efficiency


def _tower_masses(ed: KeyValueFile) -> PointMasses:
    tower = KeyValueFile(ed.path_of("TwrFile"), "ElastoDyn tower file")
    n = tower.int("NTwInpSt")
    rows = tower.table_after("AdjSSSt", n, 3, 2)  # section line, column names, units
    base, top = ed.float("TowerBsHt"), ed.float("TowerHt")
    z_nodes = base + rows[:, 0] * (top - base)
    density = rows[:, 1] * tower.float("AdjTwMa", default=1.0)
    # strips between nodes, mass at their centroid
    z_mid = 0.5 * (z_nodes[1:] + z_nodes[:-1])
    dm = 0.5 * (density[1:] + density[:-1]) * np.diff(z_nodes)
    return PointMasses(dm, np.column_stack([np.zeros_like(z_mid), np.zeros_like(z_mid), z_mid]),
                       np.zeros((dm.size, 3, 3)))


def _blade_masses(rotor: Rotor) -> PointMasses:
    """The blades' mass distribution, coned, three at 120 deg (azimuth 0 up)."""
    blade = rotor.blade
    if blade.mass_span.size < 2:
        return PointMasses.empty()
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
    m = np.concatenate(masses)
    return PointMasses(m, np.vstack(points), np.zeros((m.size, 3, 3)))


def read_elastodyn_structure(ed: KeyValueFile, turbine_or_rotor, drivetrain: Drivetrain | None = None
                             ) -> TurbineStructure:
    """The rigid tower, yaw bearing, nacelle, hub and blades of an ElastoDyn file, for
    the rotor (or turbine) read from the same deck."""
    rotor = getattr(turbine_or_rotor, "rotor", turbine_or_rotor)
    drivetrain = drivetrain or getattr(turbine_or_rotor, "drivetrain", None)
    tower_top = ed.float("TowerHt")
    apex = np.array([rotor.apex_offset[0], 0.0, tower_top + rotor.apex_offset[1]])
    yaw_bearing = PointMasses(np.array([ed.float("YawBrMass")]), np.array([[0.0, 0.0, tower_top]]),
                              np.zeros((1, 3, 3)))
    nac_cm = np.array([ed.float("NacCMxn"), ed.float("NacCMyn"), tower_top + ed.float("NacCMzn")])
    nac_mass = ed.float("NacMass")
    # NacYIner is about the yaw (tower) axis; about the nacelle CM it is smaller.
    nac_izz = ed.float("NacYIner") - nac_mass * (nac_cm[0] ** 2 + nac_cm[1] ** 2)
    nacelle = PointMasses(np.array([nac_mass]), nac_cm[None, :], np.diag([0.0, 0.0, max(nac_izz, 0.0)])[None])
    hub_axis = np.array([np.cos(rotor.shaft_tilt), 0.0, -np.sin(rotor.shaft_tilt)])
    hub = PointMasses(np.array([ed.float("HubMass")]), (apex + ed.float("HubCM") * hub_axis)[None, :],
                      (ed.float("HubIner") * np.outer(hub_axis, hub_axis))[None])
    blades = _blade_masses(rotor)
    # angular momentum of the turning parts per rotor speed: blades and hub about the
    # shaft, the generator's own inertia turning at gear x rotor speed
    r_axis = np.linalg.norm(np.cross(blades.position - apex, hub_axis), axis=1) if blades.mass.size else np.zeros(0)
    gear = drivetrain.gearbox_ratio if drivetrain is not None else 1.0
    spin = float(np.sum(blades.mass * r_axis**2)) + ed.float("HubIner") + ed.float("GenIner") * gear
    imu = np.array([ed.float("NcIMUxn"), ed.float("NcIMUyn"), tower_top + ed.float("NcIMUzn")])
    return TurbineStructure(ed.float("TowerBsHt"), tower_top, _tower_masses(ed), yaw_bearing, nacelle,
                            hub + blades, spin, imu, source=f"ElastoDyn {ed.path.name}")


def load_openfast_turbine(fst_path: str | Path, name: str | None = None) -> Turbine:
    """Build a :class:`Turbine` from an OpenFAST deck (``.fst`` and the files it names).

    Reads ElastoDyn (rotor geometry, hub and generator inertia), the ElastoDyn blade
    file (blade mass), AeroDyn15 with its blade and polar files, ServoDyn and the
    DISCON.IN it points to (rated values and limits).
    """
    fst = KeyValueFile(fst_path, "OpenFAST input file")
    ed = KeyValueFile(fst.path_of("EDFile"), "ElastoDyn file")
    ad = KeyValueFile(fst.path_of("AeroFile"), "AeroDyn file")
    sd = KeyValueFile(fst.path_of("ServoFile"), "ServoDyn file")

    blade_table = read_aerodyn_blade(ad.path_of("ADBlFile(1)"))
    polar_files = _afnames(ad)
    af_ids = blade_table[:, 6].astype(int)
    if af_ids.min() < 1 or af_ids.max() > len(polar_files):
        raise InputFileError(ad.path, f"blade airfoil ids {af_ids.min()}..{af_ids.max()} "
                             f"outside 1..{len(polar_files)}", "BlAFID")
    polars = {i: read_airfoil_polar(polar_files[i - 1]) for i in sorted(set(af_ids))}
    mass_fraction, mass_density = read_elastodyn_blade_mass(ed.path_of("BldFile1"))

    tip_radius = ed.float("TipRad")
    hub_radius = ed.float("HubRad")
    span = blade_table[:, 0]
    # AeroDyn's BlSpn runs from the root to the tip; ElastoDyn's TipRad - HubRad is the
    # same length. A mismatch means the two files describe different blades.
    if abs(span[-1] - (tip_radius - hub_radius)) > 1e-3 * tip_radius:
        raise InputFileError(ad.path, f"blade length {span[-1]:.3f} m differs from ElastoDyn "
                             f"TipRad-HubRad = {tip_radius - hub_radius:.3f} m", "BlSpn")
    blade = Blade(
        span=span,
        chord=blade_table[:, 5],
        twist=np.deg2rad(blade_table[:, 4]),
        airfoil_span=span,
        airfoils=tuple(polars[i] for i in af_ids),
        mass_span=mass_fraction * span[-1],
        mass_density=mass_density,
        precurve=blade_table[:, 1],
        presweep=blade_table[:, 2],
    )
    tilt = np.deg2rad(ed.float("ShftTilt"))
    overhang = ed.float("OverHang")
    rotor = Rotor(
        blade=blade,
        n_blades=ed.int("NumBl"),
        hub_radius=hub_radius,
        # OpenFAST: negative PreCone tilts the tips upwind; ours is positive upwind.
        cone_angle=-np.deg2rad(ed.float("PreCone(1)")),
        # OpenFAST: negative ShftTilt lifts the upwind end; ours is positive nose up.
        shaft_tilt=-tilt,
        apex_offset=(overhang * np.cos(tilt), ed.float("Twr2Shft") + overhang * np.sin(tilt)),
        tower_top_height=ed.float("TowerHt"),
        air_density=ad.float("AirDens", default=fst.float("AirDens", default=1.225)),
    )
    limits, efficiency = read_discon_limits(sd.path_of("DLL_InFile"))
    drivetrain = Drivetrain(
        gearbox_ratio=ed.float("GBRatio"),
        generator_efficiency=efficiency,
        generator_inertia=ed.float("GenIner"),
        hub_inertia=ed.float("HubIner"),
        hub_mass=ed.float("HubMass"),
    )
    return Turbine(name=name or fst.path.stem, rotor=rotor, drivetrain=drivetrain,
                   limits=limits, source=fst.path, structure=read_elastodyn_structure(ed, rotor, drivetrain))
