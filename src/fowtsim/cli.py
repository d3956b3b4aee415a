"""The ``fowtsim`` command: thin wrappers over the library."""

from __future__ import annotations

import contextlib
import gc
import logging
import sys
from pathlib import Path

import click
import numpy as np

from fowtsim.errors import FowtsimError
from fowtsim.model.choices import (DOF_NAMES, DRAG_MODELS, MASS_PRESETS, MAX_MEAN_WIND_SPEED, MOORING_MODELS,
                                   TURBULENCE_CLASSES, TURBULENCE_PERIODS)
from fowtsim.io.turbines import DEFAULT_TURBINE, MissingDependencyError

# an error fowtsim raises on purpose is the user's to read; anything else is a bug and shows its traceback
_USER_ERRORS = (FowtsimError, FileNotFoundError)


@contextlib.contextmanager
def _progress(label: str):
    """A progress bar on stderr, as a ``progress(done, total)`` callback."""
    with click.progressbar(length=1, label=label, file=sys.stderr) as bar:
        last = [0]

        def progress(done: int, total: int) -> None:
            bar.length = total
            bar.update(done - last[0])
            last[0] = done

        yield progress


def _fail(exc: Exception) -> None:
    click.echo(f"fowtsim: error: {exc}", err=True)
    sys.exit(2)


# set by entry(), the console command: only then is the process the CLI's own
_OWN_PROCESS = False


def _freeze_imported() -> None:
    """In the CLI's own process, move every object made so far (the interpreter's, the
    imported modules', numba's and xarray's) out of the cyclic collector's passes
    (``gc.freeze``): they live as long as the process, and every full pass walked them
    again. Measured 2026-12-25 with ``gc.callbacks`` on ``fowtsim run
    examples/floating/dlc16_12mps_modified.yaml`` (the kernels cached): its six full passes
    took 0.47 s, 0.20 s with the imports frozen. Called by the commands that run simulations,
    after their imports. :func:`main` called from Python (a script, ``CliRunner``) leaves
    its caller's collector alone."""
    if _OWN_PROCESS:
        gc.freeze()


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(package_name="fowtsim")
@click.option("-v", "--verbose", is_flag=True, help="Log progress and warnings.")
def main(verbose: bool) -> None:
    """fowtsim: coupled aero-hydro-mooring-servo simulation of floating wind turbines."""
    logging.basicConfig(level=logging.INFO if verbose else logging.WARNING,
                        format="%(levelname)s %(name)s: %(message)s")


@main.result_callback()
def _after_command(result, **_options) -> None:
    # A command has written its results and the process only exits now: with everything
    # frozen the interpreter's collections at exit skip it (a 120 s case's run 3.0-3.65 s
    # against 3.57-3.85 s, alternated four times, 2026-12-25). The OS frees the memory;
    # the files are closed and atexit's handlers (logging, temporary folders) still run.
    _freeze_imported()


def entry() -> None:
    """The ``fowtsim`` console command: :func:`main` in a process of its own."""
    global _OWN_PROCESS
    _OWN_PROCESS = True
    main()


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

    _freeze_imported()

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


@main.command()
@click.option("--dof", "dofs", multiple=True,
              type=click.Choice(list(DOF_NAMES)),
              help="DOF to test (repeatable; default surge, heave, pitch, yaw).")
@click.option("--platform", "platform_name", default="VolturnUS-S", show_default=True,
              help="Built-in platform name or an OpenFAST .fst file.")
@click.option("--mass", "mass_preset", type=click.Choice(list(MASS_PRESETS)), default="deck",
              show_default=True, help="System mass: from the deck's ElastoDyn, or the paper's Table 1.")
@click.option("--drag", "drag_model", type=click.Choice(list(DRAG_MODELS)),
              default="members", show_default=True, help="Viscous drag model.")
@click.option("--mooring", "mooring_model", type=click.Choice(list(MOORING_MODELS)),
              default="quasi-static", show_default=True, help="Mooring model.")
@click.option("--dt", default=0.05, show_default=True, type=click.FloatRange(min=1e-4, max=1.0),
              help="Time step [s].")
@click.option("--out", "out_dir", type=click.Path(file_okay=False, path_type=Path),
              default=Path("results/decay"), show_default=True, help="Output folder.")
@click.option("--no-plots", is_flag=True, help="Write the table only.")
def decay(dofs, platform_name, mass_preset, drag_model, mooring_model, dt, out_dir, no_plots) -> None:
    """Free-decay tests: natural frequencies and damping ratios of the floating system."""
    from fowtsim.cases.platform_runs import decay_study

    _freeze_imported()

    try:
        study = decay_study(list(dofs) or None, out_dir, platform=platform_name, mass_preset=mass_preset,
                            drag_model=drag_model, mooring_model=mooring_model, dt=dt,
                            plots=not no_plots)
    except _USER_ERRORS as exc:
        _fail(exc)
    t = study["table"]
    click.echo(f"{'dof':>6} {'f [Hz]':>9} {'T [s]':>8} {'zeta [-]':>9}")
    for k in range(len(t["dof"])):
        click.echo(f"{t['dof'][k]:>6} {t['frequency_hz'][k]:9.5f} {t['period_s'][k]:8.2f} "
                   f"{t['damping_ratio'][k]:9.4f}")
    for f in study["files"]:
        click.echo(f"wrote {f}")


@main.command()
@click.argument("case_files", nargs=-1, required=True, type=click.Path(dir_okay=False, path_type=Path))
@click.option("--out", "out_dir", type=click.Path(file_okay=False, path_type=Path),
              default=Path("results/run"), show_default=True, help="Output folder.")
@click.option("--threads", type=click.IntRange(1, 256), default=1, show_default=True,
              help="Threads for a turbine's rotor (its stations solved in parallel) and for making its "
                   "turbulent wind field; the same results.")
def run(case_files: tuple[Path, ...], out_dir: Path, threads: int) -> None:
    """Run case files: platform-only (still water, regular or JONSWAP waves), a
    bottom-fixed turbine (steady, turbulent or .bts wind with a controller) or a floating
    turbine (wind, waves and controller). Several bottom-fixed cases also get summary.csv
    and the Fig. 11 comparison; several floating ones floating_summary.csv and the
    statistics against wind speed per strategy."""
    from fowtsim.cases.runner import simulate
    from fowtsim.cases.schema import FixedTurbineCase, FloatingTurbineCase, load_case

    _freeze_imported()

    try:
        cases = [(path, load_case(path)) for path in case_files]
    except _USER_ERRORS as exc:
        _fail(exc)
    fixed_runs, floating_runs = [], []
    for path, case in cases:
        with _progress(case.name) as progress:
            try:
                result = simulate(case, out_dir, source=path, progress=progress, threads=threads)
            except _USER_ERRORS as exc:
                _fail(exc)
        if isinstance(case, FloatingTurbineCase):
            floating_runs.append(result)
        elif isinstance(case, FixedTurbineCase):
            fixed_runs.append(result)
        _print_statistics(case.name, result)
    if len(fixed_runs) > 1:
        from fowtsim.cases.fixed_runs import summarise_fixed_runs

        for f in summarise_fixed_runs(fixed_runs, out_dir):
            click.echo(f"wrote {f}")
    if len(floating_runs) > 1:
        from fowtsim.cases.floating_runs import summarise_floating_runs

        for f in summarise_floating_runs(floating_runs, out_dir):
            click.echo(f"wrote {f}")


@main.command()
@click.argument("sweep_file", type=click.Path(dir_okay=False, path_type=Path))
@click.option("--out", "out_dir", type=click.Path(file_okay=False, path_type=Path),
              default=Path("results/sweep"), show_default=True, help="Output folder (resumed if it has results).")
@click.option("--workers", default=2, show_default=True, type=click.IntRange(1, 256),
              help="Dask worker processes on this machine (one thread each).")
@click.option("--serial", is_flag=True, help="Run the cases one after another in this process.")
@click.option("--scheduler", default=None, help="Address of a running Dask scheduler to use instead.")
@click.option("--retry-failed", is_flag=True, help="Run again the cases that failed before.")
@click.option("--dry-run", is_flag=True, help="List the cases and whether they are done; run nothing.")
def sweep(sweep_file: Path, out_dir: Path, workers: int, serial: bool, scheduler: str | None, retry_failed: bool,
          dry_run: bool) -> None:
    """Run a sweep file (a base case, linked rows and a matrix of overrides: DLC tables,
    parameter studies) on Dask or serially. Each case writes its own files; cases already
    done in the output folder are skipped, so a stopped sweep resumes (results stored under
    a case's name with other settings are refused, not reused). Writes sweep_summary.csv
    (one row per case)."""
    from fowtsim.cases.sweep import case_state, load_sweep, run_sweep

    _freeze_imported()

    try:
        spec, cases = load_sweep(sweep_file)
    except _USER_ERRORS as exc:
        _fail(exc)
    if dry_run:
        for c in cases:
            click.echo(f"{c.name:<50} {case_state(out_dir, c.name):>7}  {c.values}")
        click.echo(f"{len(cases)} cases")
        return
    with _progress(spec.name) as progress:
        try:
            result = run_sweep(cases, out_dir, workers=workers, serial=serial, scheduler=scheduler,
                               retry_failed=retry_failed, progress=progress)
        except _USER_ERRORS as exc:
            _fail(exc)
    failed = {**result.failed_before, **result.failed}
    click.echo(f"{len(result.ran)} ran, {len(result.skipped)} already done, {len(failed)} failed"
               + (f" ({len(result.failed_before)} in an earlier run: --retry-failed runs them again)"
                  if result.failed_before else ""))
    for name, message in failed.items():
        click.echo(f"  {name}: {message}")
    if result.stopped is not None:
        click.echo(f"stopped: {result.stopped}; {len(result.not_run)} cases not run "
                   "(free some space and run the same command again to resume)")
    if result.summary_error is not None:
        click.echo(f"no summary: {result.summary_error}")
    else:
        click.echo(f"wrote {result.summary}")
    if failed or result.stopped is not None or result.summary_error is not None:
        sys.exit(1)


def _numbers(text: str, option: str) -> list[float]:
    """``8,10,12`` or ``8:20:2`` (start:stop:step, stop included)."""
    try:
        if ":" in text:
            start, stop, step = (float(x) for x in text.split(":"))
            if step <= 0:
                raise ValueError
            return [float(x) for x in np.arange(start, stop + 0.5 * step, step)]
        return [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise click.BadParameter(f"{text!r}: give a list 8,10,12 or a range 8:20:2", param_hint=option) from None


@main.command()
@click.option("--strategies", default="baseline,const_kbeta,modified", show_default=True,
              help="Comma-separated control strategies.")
@click.option("--winds", default="8:20:1", show_default=True, help="Mean wind speeds [m/s]: 8,10,12 or 8:20:1.")
@click.option("--parameter", default=None, help="A strategy parameter to map as well (e.g. pitch_omega).")
@click.option("--values", "values_text", default=None, help="Its values: 0.1,0.2,0.3 or 0.05:0.4:0.05.")
@click.option("--set", "fixed", multiple=True, metavar="NAME=VALUE",
              help="A strategy parameter held at one value in every decay (repeatable), e.g. pitch_kp_min=0.")
@click.option("--offset", default=2.0, show_default=True, type=float, help="Initial pitch offset [deg].")
@click.option("--duration", default=400.0, show_default=True, type=float, help="Decay duration [s].")
@click.option("--dt", default=0.1, show_default=True, type=float, help="Time step [s].")
@click.option("--mass", "mass_preset", type=click.Choice(list(MASS_PRESETS)), default="paper-table1",
              show_default=True, help="System mass preset.")
@click.option("--rotor", nargs=2, type=click.IntRange(1, 500), default=(50, 36), show_default=True,
              help="N_r N_theta of the disk.")
@click.option("--dofs", default=",".join(DOF_NAMES), show_default=True,
              help="Platform DOFs that move (the others are held), comma-separated.")
@click.option("--workers", default=2, show_default=True, type=click.IntRange(1, 256), help="Dask workers.")
@click.option("--serial", is_flag=True, help="Run in this process.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False, path_type=Path),
              default=Path("results/stability"), show_default=True, help="Output folder (resumed).")
def stability(strategies, winds, parameter, values_text, fixed, offset, duration, dt, mass_preset, rotor, dofs,
              workers, serial, out_dir) -> None:
    """Stability map: the damping ratio of the platform-pitch mode from coupled free
    decays in steady wind, over wind speed and strategy (and one controller parameter);
    negative means the oscillation grows (the negative damping of Section 4.2.1).
    Writes stability_map.csv and stability_map.png."""
    from fowtsim.cases.stability import stability_cases, stability_map

    _freeze_imported()

    if (parameter is None) != (values_text is None):
        raise click.BadParameter("give --parameter and --values together", param_hint="--parameter")
    held = {}
    for item in fixed:
        key, sep, value = item.partition("=")
        if not sep or not key.strip() or not value.strip():
            raise click.BadParameter(f"{item!r}: give NAME=VALUE, e.g. pitch_kp_min=0", param_hint="--set")
        held[key.strip()] = _parameter_value(value.strip())
    try:
        cases = stability_cases([x.strip() for x in strategies.split(",") if x.strip()], _numbers(winds, "--winds"),
                                parameter=parameter,
                                values=_numbers(values_text, "--values") if values_text else (), offset_deg=offset,
                                duration=duration, dt=dt, mass=mass_preset, rotor=tuple(rotor),
                                dofs=[x.strip() for x in dofs.split(",") if x.strip()], fixed=held)
    except _USER_ERRORS as exc:
        _fail(exc)
    with _progress("stability map") as progress:
        result = stability_map(cases, out_dir, workers=workers, serial=serial, parameter=parameter,
                               progress=progress)
    t = result["table"]
    click.echo(f"{'strategy':<14} {'wind':>5} {'value':>8} {'period':>7} {'zeta':>8}")
    for k in range(len(t["strategy"])):
        click.echo(f"{t['strategy'][k]:<14} {t['wind_speed'][k]:5.1f} {t['value'][k]:8.3g} "
                   f"{t['period_s'][k]:7.2f} {t['damping_ratio'][k]:8.4f}")
    for f in result["files"]:
        click.echo(f"wrote {f}")


def _parameter_value(text: str) -> float | bool | str:
    """A strategy parameter's value as a case file would give it: a number, true/false, or
    the text (a name, or a number with its unit: the case schema checks it)."""
    if text.lower() in ("true", "false"):
        return text.lower() == "true"
    try:
        return float(text)
    except ValueError:
        return text


def _print_statistics(name: str, result) -> None:
    s = result.statistics
    click.echo(f"== {name}")
    click.echo(f"{'channel':<12} {'units':>6} {'mean':>11} {'std':>10} {'min':>11} {'max':>11}")
    for k in range(len(s["channel"])):
        click.echo(f"{s['channel'][k]:<12} {s['units'][k]:>6} {s['mean'][k]:11.4g} {s['std'][k]:10.4g} "
                   f"{s['min'][k]:11.4g} {s['max'][k]:11.4g}")
    wall = result.dataset.attrs.get("run_time_s")
    if wall is not None:
        click.echo(f"run time {wall:.1f} s")
    for f in result.files:
        click.echo(f"wrote {f}")


@main.command()
@click.option("--mean", "mean_speed", required=True,
              type=click.FloatRange(min=0.0, max=MAX_MEAN_WIND_SPEED, min_open=True),
              help="Mean hub-height wind speed [m/s], at most the IEC class I reference speed 50 m/s.")
@click.option("--ti", "turbulence_intensity", type=float, default=None,
              help="Turbulence intensity sigma_u / V [-] (overrides --class).")
@click.option("--class", "turbulence_class", type=click.Choice(list(TURBULENCE_CLASSES)), default="B",
              show_default=True, help="IEC normal turbulence model class.")
@click.option("--duration", default=600.0, show_default=True, type=float, help="Field duration [s].")
@click.option("--dt", default=0.05, show_default=True, type=float, help="Time step [s].")
@click.option("--seed", default=1, show_default=True, type=click.IntRange(min=0), help="Random seed.")
@click.option("--shear", "shear_exponent", default=0.14, show_default=True, type=float,
              help="Power-law shear exponent of the mean wind.")
@click.option("--hub-height", default=150.0, show_default=True, type=float, help="Hub height [m].")
@click.option("--width", default=260.0, show_default=True, type=float, help="Grid width and height [m].")
@click.option("--points", "n_points", default=21, show_default=True, type=click.IntRange(2, 200),
              help="Grid points in y and in z.")
@click.option("--turbine", "turbine_name", default=DEFAULT_TURBINE, show_default=True,
              help="Turbine whose rotor defines RAwind (Eq. 33).")
@click.option("--out", "out_dir", type=click.Path(file_okay=False, path_type=Path),
              default=Path("results/wind"), show_default=True, help="Output folder.")
@click.option("--period", type=click.Choice(list(TURBULENCE_PERIODS)), default="smooth", show_default=True,
              help="The field's period: the duration rounded up to a fast FFT length, or exactly duration / dt.")
@click.option("--no-plots", is_flag=True, help="Write the field and series only.")
def wind(mean_speed, turbulence_intensity, turbulence_class, duration, dt, seed, shear_exponent,
         hub_height, width, n_points, turbine_name, out_dir, period, no_plots) -> None:
    """IEC Kaimal turbulent wind: .bts and NetCDF field, HHwind/RAwind series, spectra."""
    from fowtsim.cases.wind_study import wind_study
    from fowtsim.io.turbines import load_turbine
    from fowtsim.wind.turbulence import TurbulenceSpec

    try:
        spec = TurbulenceSpec(mean_speed=mean_speed, duration=duration, dt=dt, seed=seed,
                              turbulence_class=turbulence_class, turbulence_intensity=turbulence_intensity,
                              hub_height=hub_height, width=width, height=width, n_y=n_points, n_z=n_points,
                              shear_exponent=shear_exponent, period=period)
        rotor = load_turbine(turbine_name).rotor
    except _USER_ERRORS as exc:
        _fail(exc)
    with _progress("generating") as progress:
        try:
            study = wind_study(spec, out_dir, rotor_radius=rotor.tip_radius, hub_radius=rotor.hub_radius,
                               plots=not no_plots, progress=progress)
        except _USER_ERRORS as exc:
            _fail(exc)
    hub = study.field.u[:, int(np.argmin(np.abs(study.field.z - hub_height))),
                        int(np.argmin(np.abs(study.field.y))), 0]
    click.echo(f"hub: mean {hub.mean():.3f} m/s, TI {hub.std() / hub.mean():.4f} "
               f"(target {spec.sigma_u / mean_speed:.4f}); HHwind std {study.hub_wind.std():.3f}, "
               f"RAwind std {study.rotor_average_wind.std():.3f} m/s")
    for f in study.files:
        click.echo(f"wrote {f}")


@main.command()
@click.option("--turbine", "turbine_name", default=DEFAULT_TURBINE, show_default=True,
              help="Built-in turbine name, an OpenFAST .fst file or a windIO .yaml file.")
@click.option("--plot-gains", is_flag=True, help="Draw Fig. 12 (k_beta, k_tau, PI gains).")
@click.option("--pitch-omega", default=0.04, show_default=True, type=float, help="Pitch loop omega_des [rad/s].")
@click.option("--pitch-zeta", default=1.0, show_default=True, type=float, help="Pitch loop zeta_des [-].")
@click.option("--torque-omega", default=0.08, show_default=True, type=float, help="Torque loop omega_des [rad/s].")
@click.option("--torque-zeta", default=1.0, show_default=True, type=float, help="Torque loop zeta_des [-].")
@click.option("--out", "out_dir", type=click.Path(file_okay=False, path_type=Path),
              default=Path("results/control"), show_default=True, help="Output folder.")
def control(turbine_name, plot_gains, pitch_omega, pitch_zeta, torque_omega, torque_zeta, out_dir) -> None:
    """Controller schedule and gains (Eqs. 16-20, 29, 31); writes control_gains.csv."""
    from fowtsim.cases.control_study import gain_study
    from fowtsim.io.turbines import load_turbine

    try:
        files = gain_study(load_turbine(turbine_name), out_dir, plots=plot_gains,
                           pitch_tuning=(pitch_omega, pitch_zeta), torque_tuning=(torque_omega, torque_zeta))
    except _USER_ERRORS as exc:
        _fail(exc)
    for f in files:
        click.echo(f"wrote {f}")


@main.command()
@click.argument("folder", type=click.Path(file_okay=False, path_type=Path))
@click.option("--start", type=float, default=None,
              help="Start of the window [s] (default: each case's statistics_after; 0 for OpenFAST files).")
@click.option("--steel-m", default=4.0, show_default=True, type=click.FloatRange(min=1.0),
              help="Wöhler exponent of the steel tower and shaft.")
@click.option("--composite-m", default=10.0, show_default=True, type=click.FloatRange(min=1.0),
              help="Wöhler exponent of the composite blades.")
@click.option("--iec-class", default="I", show_default=True, type=click.Choice(["I", "II", "III"]),
              help="IEC turbine class: the Weibull mean wind speed (0.2 V_ref) of the lifetime DEL.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False, path_type=Path), default=None,
              help="Output folder (default: FOLDER).")
@click.option("--counter", default="astm", show_default=True, type=click.Choice(["astm", "pcrunch"]),
              help="Cycle counter: astm (exact ASTM E1049-85, compiled) or pcrunch (NREL pCrunch's "
                   "DEL: fatpack's count on 256 levels, ranges binned), to match a pCrunch workflow.")
@click.option("--bins", default=100, show_default=True, type=click.IntRange(min=1),
              help="Range bins of the pcrunch counter (pCrunch's rainflow_bins).")
@click.option("--equivalent-frequency", "f_eq", default=1.0, show_default=True, type=click.FloatRange(min=0.0, min_open=True),
              help="Frequency [Hz] of the DEL's reference cycles: N_eq = f_eq x the window's length.")
@click.option("--no-plots", is_flag=True, help="Write the tables only.")
def loads(folder: Path, start, steel_m, composite_m, iec_class, out_dir, counter, bins, f_eq, no_plots) -> None:
    """Fatigue (damage-equivalent loads, rainflow by ASTM E1049 or pCrunch) and extremes of the
    structural load channels of every run in FOLDER: fowtsim .nc results (a run or a
    sweep folder) and OpenFAST .outb/.out files, in one table; lifetime DEL per strategy
    over the wind speeds (Weibull). Writes loads_summary.csv, loads_lifetime.csv and
    del_vs_wind.png."""
    from fowtsim.cases.loads_study import loads_report

    try:
        report = loads_report(folder, start=start, steel_exponent=steel_m, composite_exponent=composite_m,
                              iec_class=iec_class, out_dir=out_dir, plot=not no_plots, counter=counter,
                              bins=bins, equivalent_frequency=f_eq)
    except _USER_ERRORS as exc:
        _fail(exc)
    runs = report.runs
    dels = [k for k in runs if k.endswith("_del")]
    main_dels = [f"{c}_del" for c in ("TwrBsMyt", "TwrBsMxt", "YawBrMyp", "RotThrust") if f"{c}_del" in runs]
    click.echo(f"{len(runs['case'])} runs, {len(dels)} load channels; DEL ({f_eq:g} Hz, {counter} count) of:")
    for k in range(len(runs["case"])):
        shown = "  ".join(f"{name[:-4]} {runs[name][k]:.4g}" for name in (main_dels or dels[:4]))
        click.echo(f"{runs['case'][k]:<40} {runs['strategy'][k]:<14} {runs['mean_wind_speed'][k]:6.2f}  {shown}")
    if report.skipped:
        click.echo(f"left out {len(report.skipped)} failed runs: {', '.join(report.skipped)}")
    for f in report.files:
        click.echo(f"wrote {f}")


@main.command()
@click.option("--study", "studies", multiple=True,
              help="A study to run (repeatable): steady, fixed, gains, still-water, imposed-motion, regular-waves, "
                   "table5, dlc16, table6, steady-vs-turbulent, stability, openfast; default all.")
@click.option("--quick", is_flag=True, help="Shortened durations and thinned sweeps (minutes, not the paper's conditions).")
@click.option("--workers", default=2, show_default=True, type=click.IntRange(1, 256),
              help="Dask worker processes on this machine (one thread each); 1 runs in this process.")
@click.option("--scheduler", default=None, help="Address of a running Dask scheduler to use instead.")
@click.option("--openfast-dir", type=click.Path(file_okay=False, path_type=Path), default=None,
              help="OpenFAST outputs (caseX-stats_last300.json, caseX-key_channels.csv.gz) for the openfast study.")
@click.option("--out", "out_dir", type=click.Path(file_okay=False, path_type=Path),
              default=Path("results/reproduce"), show_default=True, help="Output folder (resumed if it has results).")
@click.option("--markdown-copy", type=click.Path(dir_okay=False, path_type=Path), default=None,
              help="Also write the Markdown report (without figure links) here, e.g. docs/paper-comparison.md.")
def reproduce(studies, quick, workers, scheduler, openfast_dir, out_dir, markdown_copy) -> None:
    """Every study of the paper in one command: runs their cases (resumable: a stopped
    run picks up where it stopped), then writes OUT/report.html (one file, figures
    embedded), OUT/report.md and OUT/report.json: the paper's printed values beside ours
    and each of its claims with a verdict (holds / does not hold / not comparable)."""
    from fowtsim.cases.reproduce import reproduce as run_reproduce

    _freeze_imported()

    def progress(label: str, done: int, total: int) -> None:
        click.echo(f"{label}: {done}/{total} cases", err=True)

    try:
        report, files = run_reproduce(out_dir, studies or ("all",), quick=quick, workers=workers,
                                      scheduler=scheduler, openfast_dir=openfast_dir,
                                      markdown_copy=markdown_copy, progress=progress)
    except _USER_ERRORS as exc:
        _fail(exc)
    for s in report.studies:
        counts = ", ".join(f"{v} {k}" for k, v in s.cases.items())
        click.echo(f"{s.name:<20} {s.wall_time_s:8.1f} s  {counts}")
    click.echo(f"{'claim':<100} verdict")
    for s, c in report.claims:
        click.echo(f"{(s.name + ': ' + c.text)[:99]:<100} {c.verdict}")
    click.echo(f"wall time {report.wall_time_s / 60:.1f} min")
    for f in files:
        click.echo(f"wrote {f}")


if __name__ == "__main__":  # pragma: no cover
    entry()
