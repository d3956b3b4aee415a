"""Reader for windIO turbine ontology files (windIO 2.x, e.g. the IEA 15 MW and 22 MW).

windIO gives the blade shape, aerofoil polars, hub/drivetrain geometry and the control
block; hub and generator masses are read when the file carries ``elastic_properties``
(the VolturnUS-S file of the IEA 15 MW does not, its monopile sibling does).
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

import numpy as np

from fowtsim.io.errors import InputFileError, require_file
from fowtsim.model.rotor import Airfoil, Blade, Rotor
from fowtsim.model.turbine import Drivetrain, OperatingLimits, Turbine

log = logging.getLogger(__name__)

_RPM = np.pi / 30.0


def read_windio_yaml(path: str | Path) -> dict:
    """The windIO file as a plain dict (windIO's own YAML loader)."""
    p = require_file(path, "windIO turbine file")
    import windIO

    try:
        data = windIO.load_yaml(str(p))
    except Exception as exc:  # ruamel raises many types for malformed YAML
        raise InputFileError(p, f"not a readable YAML file ({type(exc).__name__}: {exc})") from None
    if not isinstance(data, dict) or "components" not in data:
        raise InputFileError(p, "not a windIO turbine file (no 'components' block)")
    return data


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
        raise InputFileError(path, f"grid and values differ in length or have < 2 points", dotted)
    return grid, values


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
                  mass_span=mass_span, mass_density=mass)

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
