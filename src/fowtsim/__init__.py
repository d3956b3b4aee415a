"""fowtsim: fast coupled aero-hydro-mooring-servo simulation of floating offshore wind turbines.

The public API is imported lazily so that ``import fowtsim`` does no work (no numba
compilation, no file reading)::

    import fowtsim
    case = fowtsim.load_case("examples/floating/table5_regular_12mps_modified.yaml")
    run = fowtsim.simulate(case, "results/table5")       # run.dataset, run.statistics
    spec, cases = fowtsim.load_sweep("examples/sweeps/regular_waves_fig19.yaml")
    fowtsim.run_sweep(cases, "results/fig19", workers=2)  # Dask, resumable
    ds = fowtsim.open_sweep("results/fig19")              # one Dataset over the varied keys
    sim = fowtsim.Simulation("examples/floating/table5_regular_12mps_modified.yaml")
    sim.run_until(100.0); sim.command(pitch=0.1); sim.step()   # step API for control research
"""

from __future__ import annotations

__version__ = "0.1.0"

_LAZY = {
    "load_turbine": "fowtsim.io.turbines",
    "builtin_turbines": "fowtsim.io.turbines",
    "load_platform": "fowtsim.io.platforms",
    "load_case": "fowtsim.cases.schema",
    "simulate": "fowtsim.cases.runner",
    "load_sweep": "fowtsim.cases.sweep",
    "run_sweep": "fowtsim.cases.sweep",
    "Simulation": "fowtsim.cases.simulation",
    "open_sweep": "fowtsim.io.results",
}
__all__ = [*_LAZY, "__version__"]


def __getattr__(name: str):
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'fowtsim' has no attribute {name!r}")
    import importlib

    return getattr(importlib.import_module(module), name)
