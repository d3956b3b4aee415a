"""The wind study: generate an IEC turbulent field, write it (TurbSim ``.bts`` and
NetCDF), the hub-height and rotor-averaged series (paper Eqs. 32-33, Fig. 10a), and
figures of the spectra and coherence against their IEC targets."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np
import xarray as xr

from fowtsim.io.results import write_results
from fowtsim.io.tables import write_csv
from fowtsim.io.turbsim import TurbSimGrid, write_bts
from fowtsim.post.spectra import coherence, power_spectrum
from fowtsim.wind.field import WindField, rotor_average_series
from fowtsim.wind.turbulence import TurbulenceSpec, generate_turbulence, iec_coherence, target_spectra


@dataclass
class WindStudy:
    field: WindField
    hub_wind: np.ndarray
    rotor_average_wind: np.ndarray
    files: list[Path]


def field_dataset(field: WindField, spec: TurbulenceSpec) -> xr.Dataset:
    t = np.arange(field.n_steps) * field.dt
    dims = ("time", "z", "y")
    data = {name: (dims, field.u[..., k], {"units": "m/s", "long_name": f"{long} wind component"})
            for k, (name, long) in enumerate((("u", "downwind"), ("v", "lateral"), ("w", "vertical")))}
    ds = xr.Dataset(data, coords={"time": ("time", t, {"units": "s"}), "z": ("z", field.z, {"units": "m"}),
                                  "y": ("y", field.y, {"units": "m"})})
    ds.attrs.update(mean_speed=spec.mean_speed, hub_height=spec.hub_height, sigma_u=spec.sigma_u,
                    turbulence_class=spec.turbulence_class if spec.turbulence_intensity is None else "explicit",
                    turbulence_intensity=spec.sigma_u / spec.mean_speed, shear_exponent=spec.shear_exponent,
                    seed=spec.seed, periodic=1, model="IEC 61400-1 Kaimal, exponential coherence (fowtsim)")
    return ds


def wind_study(spec: TurbulenceSpec, out_dir: str | Path | None = None, *, rotor_radius: float = 120.97,
               hub_radius: float = 3.97, plots: bool = True, write_field: bool = True,
               progress: Callable[[int, int], None] | None = None) -> WindStudy:
    """Generate the field of ``spec``; with ``out_dir`` write ``wind.bts``, ``wind.nc``,
    ``wind_series.csv`` (time, HHwind, RAwind) and the figures, each atomically."""
    field = generate_turbulence(spec, progress=progress)
    hh, ra = rotor_average_series(field, spec.hub_height, hub_radius, rotor_radius)
    files: list[Path] = []
    if out_dir is None:
        return WindStudy(field, hh, ra, files)
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    t = np.arange(field.n_steps) * field.dt
    files.append(write_csv({"time_s": t, "HHwind_m_per_s": hh, "RAwind_m_per_s": ra}, out / "wind_series.csv"))
    if write_field:
        grid = TurbSimGrid(y=field.y, z=field.z, dt=field.dt, u=field.u, hub_height=spec.hub_height,
                           hub_speed=spec.mean_speed, tower=np.zeros((field.n_steps, 0, 3), np.float32),
                           z_tower=np.zeros(0), periodic=True,
                           description=f"fowtsim IEC Kaimal V={spec.mean_speed} sigma={spec.sigma_u:.3f} "
                                       f"seed={spec.seed}")
        files.append(write_bts(grid, out / "wind.bts"))
        write_results(field_dataset(field, spec), out / "wind.nc")
        files.append(out / "wind.nc")
    if plots:
        files += _figures(field, spec, hh, ra, out)
    return WindStudy(field, hh, ra, files)


def _figures(field: WindField, spec: TurbulenceSpec, hh, ra, out: Path) -> list[Path]:
    from fowtsim.plots.wind import plot_coherence, plot_spectra, plot_wind_series

    t = np.arange(field.n_steps) * field.dt
    iz = int(np.argmin(np.abs(field.z - spec.hub_height)))
    iy = int(np.argmin(np.abs(field.y)))
    files = [plot_wind_series(t, hh, ra, out / "fig10a_wind_series.png",
                              f"V = {spec.mean_speed} m/s, TI = {spec.sigma_u / spec.mean_speed:.3f}, "
                              f"seed {spec.seed}")]
    f_target, targets = target_spectra(spec)
    segment = min(field.n_steps * field.dt / 8, 600.0)
    curves = []
    for k, label in enumerate("uvw"):
        f, s = power_spectrum(field.u[:, iz, iy, k], field.dt, segment)
        curves.append((label, f, s, np.interp(f, f_target, targets[k])))
    files.append(plot_spectra(curves, out / "spectra.png"))
    coh = []
    dy = field.y[1] - field.y[0] if field.y.size > 1 else 0.0
    for steps in (1, 4):
        if steps < field.y.size:
            # every lateral pair of this separation, spectra pooled (see post.spectra.coherence)
            left = field.u[:, :, : field.y.size - steps, 0].reshape(field.n_steps, -1).T
            right = field.u[:, :, steps:, 0].reshape(field.n_steps, -1).T
            f, c = coherence(left, right, field.dt, segment)
            sep = steps * dy
            coh.append((f"{sep:g} m", f, c, iec_coherence(f, sep, spec.mean_speed, spec.coherence_scale)))
    if coh:
        files.append(plot_coherence(coh, out / "coherence.png"))
    return files
