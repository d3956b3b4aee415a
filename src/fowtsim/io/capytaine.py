"""Capytaine's xarray results as a :class:`HydroDatabase`.

Capytaine writes complex amplitudes for e^{-i omega t} (and the incident wave
e^{i (k x - omega t)}); fowtsim, like WAMIT, uses e^{+i omega t}. Both describe the same
real signal when the amplitude is conjugated, which is the whole conversion.
"""

from __future__ import annotations

import numpy as np

from fowtsim.model.platform import HydroDatabase

DOFS = ("Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw")


def hydro_database_from_capytaine(ds, source: str = "capytaine") -> HydroDatabase:
    """Convert a dataset from :func:`fowtsim.hydro.capytaine_bridge.solve_platform`."""
    sel = dict(radiating_dof=list(DOFS), influenced_dof=list(DOFS))
    added = ds["added_mass"].sel(**sel).transpose("omega", "influenced_dof", "radiating_dof").values
    damping = ds["radiation_damping"].sel(**sel).transpose("omega", "influenced_dof", "radiating_dof").values
    a_inf = ds["added_mass_inf"].sel(**sel).transpose("influenced_dof", "radiating_dof").values
    exc = ds["excitation_force"].sel(influenced_dof=list(DOFS)).transpose(
        "omega", "wave_direction", "influenced_dof").values
    c = ds["hydrostatic_stiffness_6"].sel(**sel).transpose("influenced_dof", "radiating_dof").values
    heading = np.asarray(ds["wave_direction"].values, float)
    depth = float(np.atleast_1d(ds["water_depth"].values)[0])
    return HydroDatabase(
        omega=np.asarray(ds["omega"].values, float), added_mass=added, radiation_damping=damping,
        added_mass_inf=a_inf, added_mass_zero=None, wave_heading=heading,
        excitation=np.conj(exc), hydrostatic_stiffness=c,
        displaced_volume=float(ds["displaced_volume"].values),
        center_of_buoyancy=np.asarray(ds["center_of_buoyancy_point"].values, float),
        water_density=float(np.atleast_1d(ds["rho"].values)[0]),
        gravity=float(np.atleast_1d(ds["g"].values)[0]), water_depth=depth,
        source=f"{source} ({int(ds.attrs.get('n_panels', 0))} panels)",
    )
