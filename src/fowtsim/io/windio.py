"""Reader for windIO turbine ontology files (windIO 2.x, e.g. the IEA 15 MW and 22 MW).

windIO gives the blade shape, aerofoil polars, hub/drivetrain geometry and the control
block; hub and generator masses are read when the file carries ``elastic_properties``
(the VolturnUS-S file of the IEA 15 MW does not, its monopile sibling does).
"""

from __future__ import annotations

import copy
import functools
import hashlib
import json
import logging
from importlib import metadata
from pathlib import Path
from typing import Any

import numpy as np

from fowtsim._numerics.jit import cache_enabled, cache_root
from fowtsim.io.errors import InputFileError, require_file
from fowtsim.io.tables import atomic_path
from fowtsim.io.yaml12 import load_yaml12
from fowtsim.model.platform import Member
from fowtsim.model.rotor import Airfoil, Blade, Rotor
from fowtsim.model.turbine import Drivetrain, OperatingLimits, Turbine

log = logging.getLogger(__name__)

_RPM = np.pi / 30.0


# Bump when what this module keeps of a parsed file changes: older cached parses are then
# never read.
PARSE_CACHE_VERSION = 1


def read_windio_yaml(path: str | Path) -> dict:
    """The windIO file as a plain dict (the document windIO's own YAML reader gives, read by
    libyaml: :mod:`fowtsim.io.yaml12`), checked against windIO's turbine schema. Parsed
    once per process while the file is unchanged (its size and modification time), and
    kept on disk across processes (:func:`_cached_parse`): the parse and the check take
    0.7-1 s for the IEA 15 MW file (ruamel's pure-Python read took 2 s), which every run
    and every worker of a sweep would otherwise pay. Each call gets its own copy."""
    p = require_file(path, "windIO turbine file")
    st = p.stat()
    return copy.deepcopy(_parsed_windio(str(p.resolve()), st.st_size, st.st_mtime_ns))


@functools.lru_cache(maxsize=8)
def _parsed_windio(path: str, size: int, mtime_ns: int) -> dict:
    return _cached_parse(Path(path))


def _cached_parse(p: Path) -> dict:
    """windIO's parse of ``p``, validated, from ``$FOWTSIM_CACHE_DIR/windio`` when the same
    bytes were parsed and validated before by the same windIO (a JSON file named by the
    hash of the bytes, windIO's version and :data:`PARSE_CACHE_VERSION`), else parsed,
    validated and stored there. A file that includes others (``!include``) is not cached:
    its bytes do not say what it contains. ``FOWTSIM_WINDIO_CACHE=off`` turns it off."""
    raw = p.read_bytes()
    use = cache_enabled("FOWTSIM_WINDIO_CACHE") and b"!include" not in raw
    stored = None
    if use:
        key = hashlib.sha256(raw + f"|windIO {metadata.version('windIO')}|{PARSE_CACHE_VERSION}".encode()).hexdigest()
        stored = cache_root() / "windio" / f"{key[:32]}.json"
        try:
            return json.loads(stored.read_text())
        except (OSError, ValueError):
            pass  # not there or not whole: parse it again
    data = _parse(p)
    if stored is not None and _plain(data):
        try:
            stored.parent.mkdir(parents=True, exist_ok=True)
            with atomic_path(stored) as tmp:
                tmp.write_text(json.dumps(data))
        except OSError as exc:  # a read-only or full disk costs the next process the parse, nothing more
            log.warning("could not keep the parsed windIO file in %s: %s", stored.parent, exc)
    return data


def _plain(node: Any) -> bool:
    """Whether JSON gives the node back as it is (string keys, YAML's scalars)."""
    if isinstance(node, dict):
        return all(isinstance(k, str) and _plain(v) for k, v in node.items())
    if isinstance(node, list):
        return all(_plain(v) for v in node)
    return node is None or type(node) in (str, int, float, bool)


def _parse(p: Path) -> dict:
    import windIO

    try:
        data = load_yaml12(p, windIO.load_yaml)
    except Exception as exc:  # ruamel raises many types for malformed YAML
        raise InputFileError(p, f"not a readable YAML file ({type(exc).__name__}: {exc})") from None
    if not isinstance(data, dict) or "components" not in data:
        raise InputFileError(p, "not a windIO turbine file (no 'components' block)")
    _check_schema(p, data)
    return data


def _check_schema(path: Path, data: dict) -> None:
    """windIO's own validation against its turbine schema (extra keys allowed, as windIO's
    example files carry some); its findings, each with the key's path, as one error.
    These are the steps of ``windIO.validate(data, "turbine/turbine_schema",
    restrictive=False)``, with the schema read by :func:`fowtsim.io.yaml12.load_yaml12`
    (0.48 s of windIO's 0.7 s was its pure-Python read of the schema) and checked as
    windIO checks it: the draft the schema names, windIO's registry, windIO's messages."""
    import jsonschema
    import windIO
    from windIO.schemas import schema_validation_error_formatter, schemaPath
    from windIO.validator import registry

    schema = load_yaml12(schemaPath / "turbine" / "turbine_schema.yaml", windIO.load_yaml)
    try:
        cls = jsonschema.validators.validator_for(schema)
        cls.check_schema(schema)
        schema_validation_error_formatter(cls(schema, registry=registry).iter_errors(data), schema["$id"])
    except jsonschema.exceptions.ValidationError as exc:
        found = [line.split(": ", 1)[1] for line in exc.message.splitlines() if line.startswith("Error ")]
        raise InputFileError(path, "does not follow windIO's turbine schema: " + "; ".join(found or [exc.message])) \
            from None


def _get(data: dict, dotted: str, path: Path, default: Any = ...) -> Any:
    node: Any = data
    for part in dotted.split("."):
        if not isinstance(node, dict) or part not in node:
            if default is not ...:
                return default
            raise InputFileError(path, "required key is missing", dotted)
        node = node[part]
    return node


def _curve(data: dict, dotted: str, path: Path) -> tuple[np.ndarray, np.ndarray]:
    node = _get(data, dotted, path)
    try:
        grid = np.asarray(node["grid"], float)
        values = np.asarray(node["values"], float)
    except (KeyError, TypeError, ValueError):
        raise InputFileError(path, "expected a {grid, values} pair of numbers", dotted) from None
    if grid.shape != values.shape or grid.size < 2:
        raise InputFileError(path, "grid and values differ in length or have < 2 points", dotted)
    return grid, values


def _axis_offset(data: dict, dotted: str, path: Path, grid: np.ndarray) -> np.ndarray:
    """The reference axis's x (prebend) or y (sweep) on ``grid`` [m]; windIO files write
    a straight axis as a single point, which is a constant here."""
    node = _get(data, dotted, path, default=None)
    if node is None:
        return np.zeros(0)
    try:
        at = np.atleast_1d(np.asarray(node["grid"], float))
        values = np.atleast_1d(np.asarray(node["values"], float))
    except (KeyError, TypeError, ValueError):
        raise InputFileError(path, "expected a {grid, values} pair of numbers", dotted) from None
    if at.shape != values.shape or at.size < 1:
        raise InputFileError(path, "grid and values differ in length or are empty", dotted)
    if at.size == 1:
        return np.full(grid.size, values[0])
    return np.interp(grid, at, values)


def _airfoil(entry: dict, path: Path) -> Airfoil:
    name = entry.get("name", "?")
    polars = entry.get("polars") or []
    if not polars:
        raise InputFileError(path, "airfoil has no polars", f"airfoils[{name}].polars")
    polar = next((p for p in polars if p.get("configuration", "default") == "default"), polars[0])
    re_sets = polar.get("re_sets") or []
    if not re_sets:
        raise InputFileError(path, "polar has no re_sets", f"airfoils[{name}].polars.re_sets")
    if len(re_sets) > 1:
        log.info("%s: airfoil %s has %d Reynolds numbers; using the first", path, name, len(re_sets))
    rs = re_sets[0]
    try:
        alpha = np.asarray(rs["cl"]["grid"], float)
        cl = np.asarray(rs["cl"]["values"], float)
        cd = np.interp(alpha, np.asarray(rs["cd"]["grid"], float), np.asarray(rs["cd"]["values"], float))
        cm = None
        if "cm" in rs:
            cm = np.interp(alpha, np.asarray(rs["cm"]["grid"], float), np.asarray(rs["cm"]["values"], float))
    except (KeyError, TypeError, ValueError):
        raise InputFileError(path, "cl/cd need {grid, values}", f"airfoils[{name}].polars.re_sets") from None
    try:
        return Airfoil(name=name, alpha_deg=alpha, cl=cl, cd=cd, cm=cm,
                       reynolds=float(rs.get("re", np.nan)),
                       relative_thickness=entry.get("rthick"))
    except ValueError as exc:
        raise InputFileError(path, str(exc), f"airfoils[{name}]") from None


def load_windio_turbine(path: str | Path, name: str | None = None,
                        generator_efficiency: float = 1.0,
                        max_pitch_deg: float = 25.0) -> Turbine:
    """Build a :class:`Turbine` from a windIO turbine file.

    Parameters
    ----------
    path : path of the windIO YAML file.
    generator_efficiency : float
        windIO has no generator efficiency; rated generator torque is
        ``rated_power / (generator_efficiency * rated_rotor_speed)``.
    max_pitch_deg : float
        Operational upper pitch limit (windIO's ``max_pitch_limit`` is the physical
        feather stop, 90 deg); 25 deg as in the paper.
    """
    p = require_file(path, "windIO turbine file")
    data = read_windio_yaml(p)
    blade_key = "components.blade"
    z_grid, z = _curve(data, f"{blade_key}.reference_axis.z", p)
    chord_grid, chord = _curve(data, f"{blade_key}.outer_shape.chord", p)
    twist_grid, twist_deg = _curve(data, f"{blade_key}.outer_shape.twist", p)
    span_of = lambda g: np.interp(g, z_grid, z - z[0])  # noqa: E731 - span from non-dimensional grid

    grid = chord_grid
    span = span_of(grid)
    by_name = {a.get("name"): a for a in _get(data, "airfoils", p)}
    positions = _get(data, f"{blade_key}.outer_shape.airfoils", p)
    airfoils, airfoil_span = [], []
    for item in positions:
        af_name = item.get("name")
        if af_name not in by_name:
            raise InputFileError(p, f"airfoil {af_name!r} is not defined under 'airfoils'",
                                 f"{blade_key}.outer_shape.airfoils")
        airfoils.append(_airfoil(by_name[af_name], p))
        airfoil_span.append(span_of(float(item["spanwise_position"])))

    mass_span = mass = np.zeros(0)
    inertia = _get(data, f"{blade_key}.structure.elastic_properties.inertia_matrix", p, default=None)
    if inertia is not None and "mass" in inertia:
        mass_span = span_of(np.asarray(inertia["grid"], float))
        mass = np.asarray(inertia["mass"], float)
    blade = Blade(span=span, chord=chord, twist=np.deg2rad(np.interp(grid, twist_grid, twist_deg)),
                  airfoil_span=np.asarray(airfoil_span), airfoils=tuple(airfoils),
                  mass_span=mass_span, mass_density=mass,
                  precurve=_axis_offset(data, f"{blade_key}.reference_axis.x", p, grid),
                  presweep=_axis_offset(data, f"{blade_key}.reference_axis.y", p, grid))

    tower_z = _curve(data, "components.tower.reference_axis.z", p)[1]
    rotor = Rotor(
        blade=blade,
        n_blades=int(_get(data, "assembly.number_of_blades", p)),
        hub_radius=0.5 * float(_get(data, "components.hub.diameter", p)),
        cone_angle=np.deg2rad(float(_get(data, "components.hub.cone_angle", p))),
        shaft_tilt=np.deg2rad(float(_get(data, "components.drivetrain.outer_shape.uptilt", p))),
        apex_offset=(-float(_get(data, "components.drivetrain.outer_shape.overhang", p)),
                     float(_get(data, "components.drivetrain.outer_shape.distance_tt_hub", p))),
        tower_top_height=float(tower_z[-1]),
    )

    hub_ep = _get(data, "components.hub.elastic_properties", p, default={}) or {}
    gen_ep = _get(data, "components.drivetrain.generator.elastic_properties", p, default={}) or {}
    if not hub_ep or not gen_ep:
        log.warning("%s: no hub or generator elastic_properties; rotor inertia counts the blades only", p)
    drivetrain = Drivetrain(
        gearbox_ratio=float(_get(data, "components.drivetrain.gearbox.gear_ratio", p, default=1.0)),
        generator_efficiency=generator_efficiency,
        generator_inertia=float(gen_ep.get("inertia", [0.0])[0]),
        hub_inertia=float(hub_ep.get("inertia", [0.0])[0]),
        hub_mass=float(hub_ep.get("mass", 0.0)),
    )

    c = "control"
    rated_power = float(_get(data, f"{c}.rated_power", p))
    rated_speed = float(_get(data, f"{c}.rated_rotor_speed", p)) * _RPM
    limits = OperatingLimits(
        rated_power=rated_power,
        rated_rotor_speed=rated_speed,
        min_rotor_speed=float(_get(data, f"{c}.min_rotor_speed", p)) * _RPM,
        optimal_tsr=float(_get(data, f"{c}.optimal_tsr", p)),
        rated_generator_torque=rated_power / (generator_efficiency * rated_speed),
        max_generator_torque=float(_get(data, f"{c}.max_gen_torque", p)),
        min_pitch=np.deg2rad(float(_get(data, f"{c}.min_pitch_limit", p, default=0.0))),
        max_pitch=np.deg2rad(max_pitch_deg),
        max_pitch_rate=np.deg2rad(float(_get(data, f"{c}.max_pitch_rate", p, default=2.0))),
        max_torque_rate=float(_get(data, f"{c}.max_torque_rate", p, default=4.5e6)),
        cut_in_wind_speed=float(_get(data, "assembly.cut_in_wind_speed", p, default=3.0)),
        cut_out_wind_speed=float(_get(data, "assembly.cut_out_wind_speed", p, default=25.0)),
    )
    return Turbine(name=name or str(_get(data, "name", p, default=p.stem)), rotor=rotor,
                   drivetrain=drivetrain, limits=limits, source=p)


def _joint_xyz(joint: dict, path: Path) -> np.ndarray:
    loc = np.asarray(joint.get("location"), float)
    if loc.shape != (3,):
        raise InputFileError(path, "joint location needs 3 numbers",
                             f"floating_platform.joints[{joint.get('name')}]")
    if joint.get("cylindrical", False):
        r, theta = loc[0], np.deg2rad(loc[1])
        return np.array([r * np.cos(theta), r * np.sin(theta), loc[2]])
    return loc


def _half_width(member: dict, path: Path) -> float:
    """Half the width of a member across its axis (radius, or half the larger side)."""
    shape = _get(member, "outer_shape.shape", path, default="circular")
    if shape == "rectangular":
        return 0.5 * max(float(np.mean(_get(member, f"outer_shape.side_length_{k}.values", path)))
                         for k in "ab")
    return 0.5 * float(np.mean(_get(member, "outer_shape.outer_diameter.values", path)))


def read_windio_platform_members(path: str | Path) -> tuple[Member, ...]:
    """Circular members of ``components.floating_platform`` for Morison drag.

    Circular and rectangular members are read (windIO's side_length_a, side_length_b;
    windIO leaves the section rotation undefined, fowtsim puts side a horizontal).
    Joints may be Cartesian or cylindrical ([r, theta_deg, z]); ``axial_joints`` of a
    member (the pontoon ends on the column axes) become joints too. A member that
    starts or ends on another member's axial joint is trimmed by that member's radius,
    so the part inside the column carries no drag twice.
    """
    p = require_file(path, "windIO turbine file")
    data = read_windio_yaml(p)
    key = "components.floating_platform"
    joints = {j.get("name"): _joint_xyz(j, p) for j in _get(data, f"{key}.joints", p)}
    members = _get(data, f"{key}.members", p)
    radius_of_axial: dict[str, float] = {}
    for m in members:
        if m.get("joint1") not in joints or m.get("joint2") not in joints:
            continue
        a, b = joints[m["joint1"]], joints[m["joint2"]]
        half = _half_width(m, p)
        for aj in m.get("axial_joints", []) or []:
            s = float(aj["grid"])
            joints[aj["name"]] = a + s * (b - a)
            radius_of_axial[aj["name"]] = half
    out = []
    for m in members:
        name = m.get("name", "?")
        shape = _get(m, "outer_shape.shape", p, default="circular")
        if shape not in ("circular", "rectangular"):
            raise InputFileError(p, f"member {name}: only circular and rectangular members are "
                                    f"supported, got {shape!r}", f"{key}.members")
        ends = []
        for jk in ("joint1", "joint2"):
            jn = m.get(jk)
            if jn not in joints:
                raise InputFileError(p, f"member {name}: unknown joint {jn!r}", f"{key}.members.{jk}")
            ends.append(joints[jn].copy())
        axis = ends[1] - ends[0]
        length = float(np.linalg.norm(axis))
        unit = axis / length
        trim = [radius_of_axial.get(m.get("joint1"), 0.0), radius_of_axial.get(m.get("joint2"), 0.0)]
        if trim[0] + trim[1] >= length:
            continue
        ends[0] = ends[0] + trim[0] * unit
        ends[1] = ends[1] - trim[1] * unit
        cd, ca = float(m.get("Cd", 0.8)), float(m.get("Ca", 1.0))
        try:
            if shape == "rectangular":
                side_a = float(np.mean(_get(m, "outer_shape.side_length_a.values", p)))
                side_b = float(np.mean(_get(m, "outer_shape.side_length_b.values", p)))
                out.append(Member.rectangular(name, ends[0], ends[1], side_a, side_b, cd, ca))
            else:
                diameters = np.asarray(_get(m, "outer_shape.outer_diameter.values", p), float)
                out.append(Member(name=name, end_a=tuple(ends[0]), end_b=tuple(ends[1]),
                                  diameter=float(diameters.mean()), drag_coefficient=cd,
                                  added_mass_coefficient=ca))
        except ValueError as exc:
            raise InputFileError(p, str(exc), f"{key}.members[{name}]") from None
    return tuple(out)
