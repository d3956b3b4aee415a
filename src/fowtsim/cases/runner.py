"""Run any validated case: the kind picks the runner."""

from __future__ import annotations

from pathlib import Path

from fowtsim.errors import InputError


def simulate(case, out_dir: str | Path | None = None, source: str | Path | None = None, progress=None,
             threads: int = 1):
    """Run a case (a validated model, or the path of a case file) and, with ``out_dir``,
    write its files. Returns the run: ``.dataset`` (xarray), ``.statistics``, ``.files``.

    ``threads`` > 1 solves a turbine's rotor stations in parallel on that many of numba's
    threads (the results are the same bit for bit; a sweep runs one thread per worker)."""
    from fowtsim.cases.schema import FixedTurbineCase, FloatingTurbineCase, load_case

    if isinstance(case, (str, Path)):
        source = Path(case)
        case = load_case(source)
    src = Path(source) if source is not None else None
    if threads != 1:
        from fowtsim._numerics import set_threads

        try:
            set_threads(threads)
        except ValueError as exc:
            raise InputError(str(exc)) from None
    if out_dir is not None:
        from fowtsim.io.results import check_writable

        check_writable(out_dir)
    if isinstance(case, FloatingTurbineCase):
        from fowtsim.cases.floating_runs import run_floating_case

        return run_floating_case(case, out_dir, source=src, progress=progress, threads=threads)
    if isinstance(case, FixedTurbineCase):
        from fowtsim.cases.fixed_runs import run_fixed_case

        return run_fixed_case(case, out_dir, source=src, threads=threads)
    from fowtsim.cases.platform_runs import run_platform_case

    return run_platform_case(case, out_dir, source=src, progress=progress)
