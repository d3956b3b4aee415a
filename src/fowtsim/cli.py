"""The ``fowtsim`` command: thin wrappers over the library."""

from __future__ import annotations

import logging
import sys
from pathlib import Path

import click
import numpy as np

from fowtsim.io.errors import InputFileError
from fowtsim.io.turbines import DEFAULT_TURBINE, MissingDependencyError
from fowtsim.model.rotor import ModelError

_USER_ERRORS = (InputFileError, ModelError, MissingDependencyError, FileNotFoundError)


def _fail(exc: Exception) -> None:
    click.echo(f"fowtsim: error: {exc}", err=True)
    sys.exit(2)


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="fowtsim")
@click.option("-v", "--verbose", is_flag=True, help="Log progress and warnings.")
def main(verbose: bool) -> None:
    """fowtsim: coupled aero-hydro-mooring-servo simulation of floating wind turbines."""
    logging.basicConfig(level=logging.INFO if verbose else logging.WARNING,
                        format="%(levelname)s %(name)s: %(message)s")


def _turbine_info(turbine) -> str:
    r, d, lim = turbine.rotor, turbine.drivetrain, turbine.limits
    blade_mass = (float(np.trapezoid(r.blade.mass_density, r.blade.mass_span))
                  if r.blade.mass_span.size > 1 else 0.0)
    rows = [
        ("turbine", turbine.name),
        ("source", str(turbine.source)),
        ("blades", f"{r.n_blades}"),
        ("tip / hub radius [m]", f"{r.tip_radius:.3f} / {r.hub_radius:.3f}"),
        ("hub height [m]", f"{r.hub_height:.3f}"),
        ("precone / shaft tilt [deg]", f"{np.rad2deg(r.cone_angle):.2f} / {np.rad2deg(r.shaft_tilt):.2f}"),
        ("blade mass [kg]", f"{blade_mass:.0f}"),
        ("blade inertia about shaft [kg m^2]", f"{turbine.blade_inertia:.4e}"),
        ("hub inertia [kg m^2]", f"{d.hub_inertia:.4e}"),
        ("generator inertia (LSS) [kg m^2]", f"{d.generator_inertia * d.gearbox_ratio**2:.4e}"),
        ("rotor inertia I_r, Eq. (9) [kg m^2]", f"{turbine.rotor_inertia:.4e}"),
        ("rated power [MW]", f"{lim.rated_power / 1e6:.3f}"),
        ("rated / min rotor speed [rpm]",
         f"{lim.rated_rotor_speed * 30 / np.pi:.3f} / {lim.min_rotor_speed * 30 / np.pi:.3f}"),
        ("rated generator torque [MN m]", f"{lim.rated_generator_torque / 1e6:.4f}"),
        ("generator efficiency [%]", f"{100 * d.generator_efficiency:.3f}"),
        ("optimal TSR [-]", f"{lim.optimal_tsr:.2f}"),
        ("pitch range [deg]", f"{np.rad2deg(lim.min_pitch):.1f} .. {np.rad2deg(lim.max_pitch):.1f}"),
    ]
    width = max(len(k) for k, _ in rows)
    return "\n".join(f"{k:<{width}}  {v}" for k, v in rows)


@main.command()
@click.option("--turbine", "turbine_name", default=DEFAULT_TURBINE, show_default=True,
              help="Built-in turbine name, an OpenFAST .fst file or a windIO .yaml file.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False, path_type=Path),
              default=Path("results/steady"), show_default=True, help="Output folder.")
@click.option("--info", is_flag=True, help="Print the turbine data (incl. rotor inertia) and stop.")
@click.option("--n-radial", default=50, show_default=True, type=click.IntRange(1, 1000),
              help="Radial intervals N_r of the rotor disk.")
@click.option("--n-azimuth", default=36, show_default=True, type=click.IntRange(1, 1000),
              help="Azimuthal intervals N_theta of the rotor disk.")
@click.option("--shear", default=0.0, show_default=True, type=float,
              help="Power-law shear exponent of the steady wind (0: uniform, as the paper's Fig. 7).")
@click.option("--no-plots", is_flag=True, help="Write the tables only.")
def steady(turbine_name: str, out_dir: Path, info: bool, n_radial: int, n_azimuth: int,
           shear: float, no_plots: bool) -> None:
    """Steady-state operating points, sensitivities and Cp/Ct/Cq surfaces (paper Figs. 7-9)."""
    from fowtsim.io.turbines import load_turbine, rosco_performance_table

    try:
        turbine = load_turbine(turbine_name)
    except _USER_ERRORS as exc:
        _fail(exc)
    if info:
        click.echo(_turbine_info(turbine))
        return
    from fowtsim.cases.steady_study import steady_study

    reference = None
    if turbine.name.startswith("IEA-15-240-RWT"):
        try:
            reference = rosco_performance_table()
        except MissingDependencyError:
            reference = None
    try:
        study = steady_study(turbine, out_dir, n_radial, n_azimuth, shear,
                             plots=not no_plots, reference_table=reference)
    except _USER_ERRORS as exc:
        _fail(exc)
    c = study.columns
    click.echo(f"{turbine.name}: rated wind speed {study.rated_wind_speed:.3f} m/s, "
               f"rotor inertia {turbine.rotor_inertia:.4e} kg m^2")
    click.echo(f"{'V [m/s]':>8} {'region':>6} {'rpm':>7} {'pitch':>7} {'TSR':>6} "
               f"{'P_aero kW':>10} {'P_el kW':>9} {'thrust kN':>10} {'Cp':>6} {'Ct':>6}")
    for k in range(len(c["wind_speed"])):
        v = c["wind_speed"][k]
        if abs(v - round(v)) > 1e-9 and abs(v - study.rated_wind_speed) > 1e-6:
            continue
        click.echo(f"{v:8.2f} {c['region'][k]:>6} {c['rotor_speed_rpm'][k]:7.3f} "
                   f"{c['pitch_deg'][k]:7.2f} {c['tsr'][k]:6.2f} {c['aero_power_kw'][k]:10.0f} "
                   f"{c['electrical_power_kw'][k]:9.0f} {c['thrust_kn'][k]:10.0f} "
                   f"{c['cp'][k]:6.3f} {c['ct'][k]:6.3f}")
    for f in study.files:
        click.echo(f"wrote {f}")


if __name__ == "__main__":  # pragma: no cover
    main()
