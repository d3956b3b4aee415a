"""Drivers for the platform: static equilibrium, time-domain simulation (compiled loop,
or stepped from Python with MoorDyn) and free decay; results as xarray Datasets."""

from __future__ import annotations

import time as _time

import numpy as np
import xarray as xr
from scipy.optimize import root

from fowtsim._numerics import rotation_xyz
from fowtsim.errors import ModelError, SimulationError
from fowtsim.hydro.hydrostatics import additional_matrix_force, hydrostatic_gravity_force
from fowtsim.model.platform import DOF_NAMES, Platform
from fowtsim.mooring.quasistatic import QuasiStaticLines
from fowtsim.post.decay import decay_period_damping
from fowtsim.sim.platform import PlatformIntegrator, PlatformModel, SimulationUnstable
from fowtsim.sim.state import PLATFORM_CHANNELS, WAVE_CHANNEL, channel_variables, fairlead_channels
from fowtsim.waves.realisation import WaveRealisation

PROGRESS_CHUNK = 5000  # steps per call of the compiled loop when reporting progress


def static_loads(model: PlatformModel, q: np.ndarray, external: np.ndarray | None = None,
                 lines: QuasiStaticLines | None = None) -> np.ndarray:
    """Loads at rest in still water at pose q: hydrostatics, weight, the additional
    preload/stiffness, the quasi-static mooring and a constant external load."""
    q = np.asarray(q, float)
    out = np.zeros(6) if external is None else np.array(external, float)
    rot = np.empty((3, 3))
    rotation_xyz(q[3], q[4], q[5], rot)
    b, e = model.body, model.extra
    hydrostatic_gravity_force(q, rot, b.stiffness, b.buoyancy, b.center_of_buoyancy, b.weight, b.center_of_mass, out)
    additional_matrix_force(q, np.zeros(6), e.preload, e.stiffness, e.linear_damping, e.quadratic_damping, out)
    lines = model.lines if lines is None else lines
    if lines.n_lines:
        out += lines.loads(q)[0]
    return out


def static_equilibrium(model: PlatformModel, external: np.ndarray | None = None) -> np.ndarray:
    """The pose where the static loads balance (MoorDyn cases use the quasi-static lines
    of the same system for this, which agree with MoorDyn's static state)."""
    lines = model.lines
    if not lines.n_lines and model.platform.mooring is not None:
        hydro = model.platform.hydro
        lines = QuasiStaticLines.from_system(model.platform.mooring, hydro.water_density, hydro.gravity)
    scale = np.array([1e5, 1e5, 1e6, 1e8, 1e8, 1e8])
    free = [DOF_NAMES.index(d) for d in model.free_dofs]  # the held DOFs stay at zero
    q = np.zeros(6)
    if not free:
        return q

    def residual(q_free):
        pose = np.zeros(6)
        pose[free] = q_free
        return static_loads(model, pose, external, lines)[free] / scale[free]

    sol = root(residual, np.zeros(len(free)), method="hybr", options={"xtol": 1e-12})
    if not sol.success:
        raise SimulationError(f"static equilibrium not found: {sol.message}")
    q[free] = sol.x
    return q


def _dataset(model: PlatformModel, it: PlatformIntegrator, n_done: int, meta: dict) -> xr.Dataset:
    return platform_dataset(model, it.states, it.tensions, n_done, meta)


def platform_dataset(model: PlatformModel, states: np.ndarray, tensions: np.ndarray, n_done: int,
                     meta: dict) -> xr.Dataset:
    """Platform channels of steps 0..n_done: motions, wave elevation, fairlead tensions;
    ``meta`` becomes the attributes."""
    t = np.arange(n_done + 1) * model.dt
    data = channel_variables(PLATFORM_CHANNELS, states, n_done + 1)
    elevation = model.waves.elevation_series(t.size, model.dt) * model.wave_scale[: t.size]
    data.update(channel_variables((WAVE_CHANNEL,), elevation[:, None]))
    data.update(channel_variables(fairlead_channels(tensions.shape[1]), tensions, n_done + 1))
    ds = xr.Dataset(data, coords={"time": ("time", t, {"units": "s"})})
    ds.attrs.update({k: (str(v) if not isinstance(v, (int, float)) else v) for k, v in meta.items()})
    return ds


def simulate_platform(model: PlatformModel, q0: np.ndarray | None = None, v0: np.ndarray | None = None,
                      external_force: np.ndarray | None = None, moordyn_dt: float = 0.001,
                      meta: dict | None = None, progress=None) -> xr.Dataset:
    """Run the platform model from (q0, v0) (default: static equilibrium, at rest).

    ``progress(done, total)`` is called every few thousand steps when given.
    Raises :class:`SimulationUnstable` (with ``.partial`` holding the results up to the
    failure) if the state becomes non-finite or runs away.
    """
    started = _time.perf_counter()
    if q0 is None:
        q0 = static_equilibrium(model, None if external_force is None
                                else np.asarray(external_force, float).reshape(-1, 6)[0])
    meta = dict(meta or {})
    meta.update(platform=model.platform.name, waves=model.waves.description, dt=model.dt,
                drag_model=model.drag_model, mooring_model=model.mooring_model)
    if model.mooring_model == "moordyn":
        it = _run_with_moordyn(model, q0, v0, external_force, moordyn_dt, progress, meta)
    else:
        it = PlatformIntegrator(model, q0, v0, external_force)
        try:
            while it.step_index < model.n_steps:
                it.advance(PROGRESS_CHUNK)
                if progress is not None:
                    progress(it.step_index, model.n_steps)
        except SimulationUnstable as exc:
            exc.partial = _dataset(model, it, it.step_index, meta)
            raise
    meta["wall_time_s"] = round(_time.perf_counter() - started, 3)
    return _dataset(model, it, it.step_index, meta)


def _run_with_moordyn(model, q0, v0, external_force, dt_mooring, progress, meta) -> PlatformIntegrator:
    """The Python-stepped path with MoorDyn lines (:class:`MoorDynCoupling`)."""
    from fowtsim.sim.moordyn_coupling import MoorDynCoupling

    coupling = MoorDynCoupling(model.platform.mooring, dt_mooring, f"platform {model.platform.name}")
    n_steps = model.n_steps
    external = np.zeros((n_steps + 1, 6)) if external_force is None else \
        np.array(np.broadcast_to(external_force, (n_steps + 1, 6)), float)
    y0 = np.zeros(12)
    y0[:6] = q0
    if v0 is not None:
        y0[6:] = v0
    tensions = np.full((n_steps + 1, len(model.platform.mooring.lines)), np.nan)
    try:
        coupling.start(y0, external)
        it = PlatformIntegrator(model, y0[:6], y0[6:], external)
        tensions[0] = coupling.fairlead_tensions()
        try:
            for n in range(n_steps):
                coupling.before_step(n, model.dt, it.state, it.external)
                it.advance(1)
                tensions[n + 1] = coupling.fairlead_tensions()
                if progress is not None and (n + 1) % 200 == 0:
                    progress(n + 1, n_steps)
        except SimulationUnstable as exc:
            it.tensions = tensions
            exc.partial = _dataset(model, it, it.step_index, meta)
            raise
    finally:
        coupling.close()
    it.tensions = tensions
    return it


def free_decay(platform: Platform, dof: str, amplitude: float, *, duration: float = 600.0,
               dt: float = 0.05, drag_model: str = "members", mooring_model: str = "quasi-static",
               mass=None) -> tuple[xr.Dataset, dict]:
    """Free decay from the static equilibrium displaced by ``amplitude`` in ``dof``
    (m for translations, deg for rotations), in still water.

    Returns the time series and {dof, frequency_hz, period_s, damping_ratio, cycles}.
    """
    if dof not in DOF_NAMES:
        raise ModelError(f"dof must be one of {DOF_NAMES}, got {dof!r}")
    k = DOF_NAMES.index(dof)
    waves = WaveRealisation.still_water(platform.water_depth)
    model = PlatformModel.build(platform, waves, dt=dt, duration=duration, drag_model=drag_model,
                                mooring_model=mooring_model, mass=mass)
    q_eq = static_equilibrium(model)
    q0 = q_eq.copy()
    q0[k] += np.deg2rad(amplitude) if k >= 3 else amplitude
    ds = simulate_platform(model, q0, meta={"study": f"free decay, {dof} {amplitude}"})
    ch = PLATFORM_CHANNELS[k]
    period, zeta, cycles = decay_period_damping(ds.time.values, ds[ch.name].values, q_eq[k] * ch.scale)
    result = {"dof": dof, "frequency_hz": 1.0 / period if period == period else float("nan"),
              "period_s": period, "damping_ratio": zeta, "cycles": cycles,
              "equilibrium": q_eq[k] * ch.scale}
    return ds, result
