"""First-order hydrodynamic coefficients with Capytaine (BEM) from the platform members,
cached on disk.

The mesh is built from the same members that carry the Morison drag: each member is a
panelled cylinder or box (capped where it ends in open water, extended to the axis of a
member it butts against); every other member is subtracted from it by exact plane
clipping, so the joined hull is closed and has no internal panels; the part below the
still-water level is kept. A lid on the water plane suppresses irregular
frequencies. Results are Capytaine's own xarray Dataset (e^{-i omega t} convention;
:func:`fowtsim.io.capytaine.hydro_database_from_capytaine` converts them), cached as
NetCDF under a key made of the geometry, the frequencies, the depth and the versions,
so a second run costs nothing.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
from dataclasses import replace
from pathlib import Path

import numpy as np

from fowtsim._numerics.jit import cache_root
from fowtsim.errors import DependencyError, ModelError
from fowtsim.model.platform import Member

log = logging.getLogger(__name__)

CAPYTAINE_INSTALL = "pip install capytaine"


def cache_dir() -> Path:
    """``$FOWTSIM_CACHE_DIR`` or the XDG cache folder, ``fowtsim/capytaine`` inside it."""
    return cache_root() / "capytaine"


def _capytaine():
    try:
        import capytaine
    except ImportError:  # pragma: no cover - environment dependent
        raise DependencyError(f"computing a hydrodynamic database needs capytaine: run `{CAPYTAINE_INSTALL}`") from None
    return capytaine


def _joined_ends(member: Member, others: list[Member]) -> tuple[np.ndarray, np.ndarray, tuple[bool, bool]]:
    """End points extended into the members they butt against (to those members' axes),
    and for each end whether it is joined (then it carries no end cap)."""
    a, b = np.asarray(member.end_a, float), np.asarray(member.end_b, float)
    u = (b - a) / np.linalg.norm(b - a)
    ends = [a, b]
    joined = [False, False]
    for k, sign in ((0, -1.0), (1, 1.0)):
        for other in others:
            depth = other.half_extent() if other.shape == "rectangular" else 0.5 * other.diameter
            probe = ends[k] + sign * 0.5 * depth * u  # a point just inside the other member
            if other.contains(probe[None, :])[0]:
                ends[k] = ends[k] + sign * depth * u
                joined[k] = True
                break
    return ends[0], ends[1], (joined[0], joined[1])


def _rotation_onto(member: Member) -> np.ndarray:
    """Rotation taking x, y, z to the member's axis, e_a and e_b.

    A vertical circular member is turned about its axis so that its panels face the
    platform centreline the same way for every column: the three outer columns of a
    3-fold symmetric platform then get identical meshes, and so does every junction.
    """
    u, e_a, e_b = member.section_axes()
    a = np.asarray(member.end_a, float)
    radial = np.array([a[0], a[1], 0.0])
    if member.shape == "circular" and abs(u[2]) > 1 - 1e-9 and np.linalg.norm(radial) > 1e-6:
        e_a = radial / np.linalg.norm(radial)
        e_b = np.cross(u, e_a)
    return np.column_stack([u, e_a, e_b])


def _member_mesh(cpt, member: Member, panel_size: float, joined: tuple[bool, bool]):
    a, b = np.asarray(member.end_a, float), np.asarray(member.end_b, float)
    length = float(np.linalg.norm(b - a))
    n_len = max(2, int(np.ceil(length / panel_size)))
    if member.shape == "rectangular":
        n_a = max(2, int(np.ceil(member.side_a / panel_size)))
        n_b = max(2, int(np.ceil(member.side_b / panel_size)))
        missing = {side for side, j in zip(("left", "right"), joined) if j}
        mesh = cpt.mesh_parallelepiped(size=(length, member.side_a, member.side_b), center=(0, 0, 0),
                                       resolution=(n_len, n_a, n_b), missing_sides=missing,
                                       name=member.name)
    else:
        radius = 0.5 * member.diameter
        # a multiple of 6 keeps the panel pattern symmetric about 3 junctions at 120 deg
        n_theta = 6 * max(2, int(np.ceil(2 * np.pi * radius / panel_size / 6)))
        capped = not any(joined)  # capytaine caps both ends or none
        n_r = max(1, int(np.ceil(radius / panel_size))) if capped else 0
        mesh = cpt.mesh_horizontal_cylinder(length=length, radius=radius, center=(0, 0, 0),
                                            resolution=(n_r, n_theta, n_len), name=member.name)
    return mesh.rotated_with_matrix(_rotation_onto(member)).translated(0.5 * (a + b))


def _bounding_planes(member: Member, mesh) -> list[tuple[np.ndarray, np.ndarray]]:
    """The member as a convex polyhedron: (point, outward normal) of each face plane. A
    circular member is the prism of its own mesh facets, so that subtracting it cuts
    another mesh exactly where this one's panels are."""
    a, b = np.asarray(member.end_a, float), np.asarray(member.end_b, float)
    u, e_a, e_b = member.section_axes()
    planes = [(a, -u), (b, u)]
    centre = 0.5 * (a + b)
    if member.shape == "rectangular":
        for axis, half in ((e_a, 0.5 * member.side_a), (e_b, 0.5 * member.side_b)):
            planes += [(centre + half * axis, axis), (centre - half * axis, -axis)]
        return planes
    normals = mesh.faces_normals
    lateral = np.abs(normals @ u) < 1e-6
    seen: list[np.ndarray] = []
    for n, c in zip(normals[lateral], mesh.faces_centers[lateral]):
        if not any(np.dot(n, m) > 1 - 1e-9 for m in seen):
            seen.append(n)
            planes.append((c, n))
    return planes


def _clip(mesh, origin: np.ndarray, normal: np.ndarray, scale: float):
    """``mesh.clipped``, retried with the plane moved by a few micrometres when a vertex
    sits within Capytaine's tolerance of it (its clipper then rejects the intersection)."""
    for shift in (0.0, 1e-6, -1e-6, 1e-5, -1e-5):
        try:
            return mesh.clipped(origin=origin + shift * scale * normal, normal=normal)
        except ValueError:
            continue
    return mesh.clipped(origin=origin + 1e-4 * scale * normal, normal=normal)


def _subtract(mesh, planes, offset: float, scale: float):
    """The part of ``mesh`` outside the polyhedron ``planes`` moved outwards by
    ``offset`` (negative: inwards), by successive exact clipping.

    Faces wholly outside one of the planes cannot meet the polyhedron and are kept
    whole; only the others are clipped, so faces are split only where they must be.
    """
    corners = mesh.vertices[mesh.faces]  # (n_faces, 4, 3)
    clear = np.zeros(mesh.nb_faces, bool)
    for point, normal in planes:
        clear |= ((corners - (point + offset * normal)) @ normal).min(axis=1) >= -1e-9 * scale
    outside = [mesh.extract_faces(np.nonzero(clear)[0])] if clear.any() else []
    if clear.all():
        return outside
    rest = mesh.extract_faces(np.nonzero(~clear)[0])
    for point, normal in planes:
        origin = point + offset * normal
        part = _clip(rest, origin, -normal, scale)
        if part.nb_faces:
            outside.append(part)
        rest = _clip(rest, origin, normal, scale)
        if rest.nb_faces == 0:
            break
    return outside


def _overlaps(mesh, member: Member) -> bool:
    lo, hi = mesh.vertices.min(axis=0), mesh.vertices.max(axis=0)
    ends = np.array([member.end_a, member.end_b], float)
    r = member.half_extent()
    return bool(np.all(lo <= ends.max(axis=0) + r) and np.all(hi >= ends.min(axis=0) - r))


def platform_mesh(members: tuple[Member, ...], panel_size: float = 2.0):
    """The wetted hull of the members as one Capytaine mesh, clipped at the still-water
    level.

    Each member's mesh has every other member subtracted by exact plane clipping. Where
    two members share a face plane (a column keel flush with a pontoon bottom), the one
    listed first keeps it: the later member's polyhedron is shrunk by a hair, the earlier
    one's grown, so the shared face is meshed once.
    """
    cpt = _capytaine()
    submerged = [m for m in members if min(m.end_a[2], m.end_b[2]) < 0.0]
    if not submerged:
        raise ModelError("no member reaches below the still-water level: nothing to mesh")
    extended = []
    for m in submerged:
        a, b, joined = _joined_ends(m, [o for o in submerged if o is not m])
        member = replace(m, end_a=tuple(a), end_b=tuple(b))
        extended.append((member, _member_mesh(cpt, member, panel_size, joined)))
    eps = 1e-3 * panel_size
    parts = []
    for k, (member, mesh) in enumerate(extended):
        pieces = [mesh]
        for j, (other, other_mesh) in enumerate(extended):
            if j == k or not _overlaps(mesh, other):
                continue
            planes = _bounding_planes(other, other_mesh)
            offset = eps if j < k else -eps
            pieces = [q for piece in pieces for q in _subtract(piece, planes, offset, panel_size)]
        parts.extend(pieces)
    hull = cpt.Mesh.join_meshes(*parts, name="platform").clipped(origin=(0, 0, 0), normal=(0, 0, 1))
    # clipping leaves slivers along the cuts; they carry no area and only cost time
    keep = hull.faces_areas > 1e-3 * panel_size**2
    return hull.extract_faces(np.nonzero(keep)[0]) if not keep.all() else hull


def _key(members, panel_size, omega, headings, depth, rho, g) -> str:
    cpt = _capytaine()
    payload = {
        "members": [[m.name, m.shape, list(map(float, m.end_a)), list(map(float, m.end_b)),
                     float(m.diameter), float(m.side_a), float(m.side_b)] for m in members],
        "panel_size": float(panel_size), "omega": [round(float(w), 10) for w in omega],
        "headings": [round(float(h), 10) for h in headings], "depth": float(depth),
        "rho": float(rho), "g": float(g), "capytaine": cpt.__version__, "format": 2,
    }
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()[:20]


def solve_platform(members: tuple[Member, ...], omega: np.ndarray, *, headings_deg=(0.0,),
                   water_depth: float = 200.0, water_density: float = 1025.0, gravity: float = 9.80665,
                   panel_size: float = 2.0, lid: bool = True, use_cache: bool = True):
    """Radiation and diffraction of the platform hull at ``omega`` [rad/s] (plus the
    infinite-frequency limit), with hydrostatics about the reference point.

    Returns Capytaine's Dataset (complex values merged), from the cache when present.
    """
    cpt = _capytaine()
    import xarray as xr

    omega = np.asarray(omega, float)
    headings = np.deg2rad(np.asarray(headings_deg, float))
    key = _key(members, panel_size, omega, headings, water_depth, water_density, gravity)
    path = cache_dir() / f"platform_{key}.nc"
    if use_cache and path.is_file():
        log.info("capytaine database from the cache %s", path)
        with xr.open_dataset(path) as cached:
            return cpt.io.xarray.merge_complex_values(cached.load())
    mesh = platform_mesh(members, panel_size)
    lid_mesh = mesh.generate_lid(z=-0.01 * panel_size) if lid else None
    # centre of mass at the origin: the stiffness then holds no gravity term, as WAMIT's .hst
    body = cpt.FloatingBody(mesh=mesh, lid_mesh=lid_mesh,
                            dofs=cpt.rigid_body_dofs(rotation_center=(0, 0, 0)),
                            center_of_mass=(0.0, 0.0, 0.0), name="platform")
    solver = cpt.BEMSolver()
    finite = xr.Dataset(coords={"omega": omega, "wave_direction": headings,
                                "radiating_dof": list(body.dofs), "water_depth": [water_depth],
                                "rho": [water_density], "g": [gravity]})
    log.info("capytaine: %d panels, %d frequencies", mesh.nb_faces, omega.size)
    ds = solver.fill_dataset(finite, body, progress_bar=False)
    # A(infinity) does not depend on the depth; Capytaine gives it in deep water
    limit = xr.Dataset(coords={"omega": [np.inf], "radiating_dof": list(body.dofs),
                               "water_depth": [np.inf], "rho": [water_density], "g": [gravity]})
    ds_inf = solver.fill_dataset(limit, body, progress_bar=False)
    ds["added_mass_inf"] = ds_inf["added_mass"].squeeze(drop=True)
    ds["displaced_volume"] = float(body.volume)
    ds["center_of_buoyancy_point"] = ("xyz", np.asarray(body.center_of_buoyancy, float))
    ds["hydrostatic_stiffness_6"] = (("influenced_dof", "radiating_dof"),
                                     np.asarray(body.compute_hydrostatic_stiffness(rho=water_density, g=gravity)))
    ds.attrs["n_panels"] = int(mesh.nb_faces)
    ds.attrs["fowtsim_cache_key"] = key
    if use_cache:
        path.parent.mkdir(parents=True, exist_ok=True)
        tmp = path.with_name(f".{path.stem}.{os.getpid()}.nc")
        cpt.export_dataset(str(tmp), ds, format="netcdf")
        os.replace(tmp, path)
    return ds
