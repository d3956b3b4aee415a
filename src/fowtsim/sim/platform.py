"""The floating platform in the time domain: Eq. (1) with the forces of Eq. (2) and the
mooring, integrated at a fixed step by the compiled ABM4 loop.

(M + A_inf) xi'' = F_hs+weight + F_exci(t, x, y) + F_mem + F_drag + F_moor + F_add + F_ext

State y = (xi, xi') (12,), plus the radiation memory (velocity ring buffer) and the
derivative history of the integrator. The model choices (drag from members or from a
quadratic matrix, quasi-static lines or none) are made when the arrays are packed:
an unused force gets empty arrays, so the kernel has no mode switches.
``external_force`` (n_steps + 1, 6) is the hook through which the rotor (or any user
load, or MoorDyn) adds its loads, held over each step.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from fowtsim._numerics import borrowed, njit, rotation_xyz, unliteral
from fowtsim._numerics.wrench import add_forces
from fowtsim.errors import ModelError, SimulationError
from fowtsim.model.choices import DOF_NAMES
from fowtsim.hydro.excitation import ExcitationComponents, excitation_force
from fowtsim.hydro.hydrostatics import additional_matrix_force, hydrostatic_gravity_force
from fowtsim.hydro.morison import DragStrips, morison_strip_forces
from fowtsim.hydro.radiation import RadiationMemory, memory_force_add_current, memory_force_history
from fowtsim.model.platform import Platform
from fowtsim.mooring.quasistatic import QuasiStaticLines, mooring_line_forces
from fowtsim.sim.integrators import AB, AM, HISTORY, abm_correct, abm_predict, push_history
from fowtsim.waves.realisation import WaveRealisation
from fowtsim.model.choices import DRAG_MODELS, MOORING_MODELS

RUNAWAY = np.array([2000.0, 2000.0, 200.0, 1.2, 1.2, 3.2])  # |xi| beyond these: unstable


class SimulationUnstable(SimulationError):
    """The simulation produced NaN or a runaway state; carries time, state, the step
    index and the results up to that step."""

    def __init__(self, message: str, time: float, state: np.ndarray, partial=None, step: int | None = None):
        super().__init__(message)
        self.time = time
        self.state = state
        self.partial = partial
        self.step = step


def describe_state(y: np.ndarray) -> str:
    """The platform's pose, each DOF named with its unit, and which DOF is not finite or
    beyond its runaway limit (:data:`RUNAWAY`): what an unstable run's message says."""
    units = ("m", "m", "m", "deg", "deg", "deg")
    scale = (1.0, 1.0, 1.0, 180 / np.pi, 180 / np.pi, 180 / np.pi)
    pose = ", ".join(f"{n} {y[k] * scale[k]:.4g} {units[k]}" for k, n in enumerate(DOF_NAMES))
    beyond = [f"{n} (|{y[k] * scale[k]:.4g}| > {RUNAWAY[k] * scale[k]:.4g} {units[k]})" if np.isfinite(y[k])
              else f"{n} (not finite)" for k, n in enumerate(DOF_NAMES)
              if not np.isfinite(y[k]) or abs(y[k]) > RUNAWAY[k]]
    return f"platform {pose}" + (f"; beyond the runaway limit: {', '.join(beyond)}" if beyond else "")


def wave_ramp_factor(t: np.ndarray, ramp: float) -> np.ndarray:
    """(1 - cos(pi t / ramp)) / 2 up to ``ramp``, then 1 (all ones for ramp = 0)."""
    if ramp <= 0:
        return np.ones_like(t)
    return np.where(t < ramp, 0.5 * (1 - np.cos(np.pi * np.clip(t, 0, ramp) / ramp)), 1.0)


class BodyArrays(NamedTuple):
    """Hydrostatics and weight of the rigid body."""

    stiffness: np.ndarray         # (6, 6) hydrostatic stiffness of the waterplane [N/m, N, N m]
    buoyancy: float               # rho g V of the displaced volume [N]
    center_of_buoyancy: np.ndarray  # (3,) at rest, platform frame [m]
    weight: float                 # m g of the whole system [N]
    center_of_mass: np.ndarray    # (3,) platform frame [m]


class ExtraMatrices(NamedTuple):
    """HydroDyn's additional loads: F = F0 - C q - B v - B_quad |v| v."""

    preload: np.ndarray           # (6,) AddF0 [N, N m]
    stiffness: np.ndarray         # (6, 6) AddCLin
    linear_damping: np.ndarray    # (6, 6) AddBLin
    quadratic_damping: np.ndarray  # (6, 6) AddBQuad (zeros unless the drag model is "quadratic")


class ExcitationArrays(NamedTuple):
    """First-order wave excitation by component (:class:`ExcitationComponents`)."""

    omega: np.ndarray     # (n,) component frequencies [rad/s]
    kx: np.ndarray        # (n,) wave-number components along x [1/m]
    ky: np.ndarray        # (n,) along y [1/m]
    phase: np.ndarray     # (n,) phases [rad]
    coeff_re: np.ndarray  # (n, 6) real part of the force per component [N, N m]
    coeff_im: np.ndarray  # (n, 6) imaginary part
    scale: np.ndarray     # (n_steps + 1,) the wave ramp at every step


class RadiationArrays(NamedTuple):
    """The radiation memory kernel, sparse by DOF pair (:class:`RadiationMemory`)."""

    kernel: np.ndarray    # (n_lags, n_pairs) K(k dt) with the trapezoid weights folded in
    row: np.ndarray       # (n_pairs,) force DOF of each pair
    col: np.ndarray       # (n_pairs,) velocity DOF
    row_kernel: np.ndarray  # (n_lags * 12,) two pairs a force DOF, or empty (RadiationMemory.by_force_row)
    row_col: np.ndarray     # (12,) uint64 their velocity DOFs, or empty


class DragArrays(NamedTuple):
    """Morison drag strips (:class:`DragStrips`) and the wave velocity at them."""

    position: np.ndarray     # (n, 3) strip centres, platform frame [m]
    axis: np.ndarray         # (n, 3) member axes
    section_a: np.ndarray    # (n, 3) first section axis
    section_b: np.ndarray    # (n, 3) second section axis
    coefficient: np.ndarray  # (n, 3) 1/2 rho Cd D L (round), or the e_a and e_b terms (rectangular) [kg/m]
    velocity: np.ndarray     # (n_steps + 1, n, 3) wave particle velocity at the strips [m/s]


class PlatformArrays(NamedTuple):
    """Everything the compiled platform loads read, built once per run by
    :meth:`PlatformModel.packed`."""

    inv_mass: np.ndarray  # (6, 6) inverse of M + A_inf
    body: BodyArrays
    extra: ExtraMatrices
    excitation: ExcitationArrays
    radiation: RadiationArrays
    drag: DragArrays
    mooring: tuple        # (anchor, fairlead, properties) of :func:`fowtsim.mooring.quasistatic.mooring_force`


class PlatformState(NamedTuple):
    """What a time loop carries from step to step (built by :func:`platform_state`)."""

    y: np.ndarray         # (n_state,) the state, xi and xi' first
    f_hist: np.ndarray    # (HISTORY, n_state) derivative history of the multistep integrator
    vel_hist: np.ndarray  # (n_lags, 6) ring buffer of past velocities (radiation memory)
    hv: np.ndarray        # (n_lines, 2) mooring warm start (fairlead H, V)
    counters: np.ndarray  # (2,) int64: derivatives in the history, ring-buffer head


def platform_state(y: np.ndarray, model: "PlatformModel") -> PlatformState:
    return PlatformState(y, np.zeros((HISTORY, y.size)), model.radiation.empty_history(), model.lines.warm_start(),
                         np.zeros(2, np.int64))


@dataclass(frozen=True, eq=False)
class PlatformModel:
    """Everything the compiled loop needs, packed as arrays (built once per case)."""

    platform: Platform
    waves: WaveRealisation
    dt: float
    n_steps: int
    drag_model: str
    mooring_model: str
    inv_mass: np.ndarray
    body: BodyArrays
    extra: ExtraMatrices
    excitation: ExcitationComponents
    radiation: RadiationMemory
    strips: DragStrips
    strip_velocity: np.ndarray
    lines: QuasiStaticLines
    wave_scale: np.ndarray
    free_dofs: tuple[str, ...] = DOF_NAMES

    @staticmethod
    def build(platform: Platform, waves: WaveRealisation, *, dt: float, duration: float,
              drag_model: str = "members", mooring_model: str = "quasi-static",
              radiation_memory: float = 60.0, strip_length: float = 2.0,
              mass=None, wave_ramp: float = 0.0, free_dofs=DOF_NAMES) -> PlatformModel:
        """Pack a platform, a sea state and the model choices for the compiled loop.

        ``wave_ramp`` [s]: the excitation and the wave kinematics are ramped in with a
        smooth (1 - cos)/2 over this time, so a run starts without a transient kick.
        ``free_dofs``: the DOFs that move (ElastoDyn's PtfmSgDOF .. PtfmYDOF); the others
        are held where a run starts them (:func:`free_dof_inverse_mass`).
        """
        if drag_model not in DRAG_MODELS:
            raise ModelError(f"drag model must be one of {DRAG_MODELS}, got {drag_model!r}")
        if mooring_model not in MOORING_MODELS:
            raise ModelError(f"mooring model must be one of {MOORING_MODELS}, got {mooring_model!r}")
        if not dt > 0 or not duration > 0:
            raise ModelError(f"dt and duration must be positive, got {dt} s and {duration} s")
        hydro = platform.hydro
        mass = mass or platform.mass
        n_steps = int(round(duration / dt))
        m_total = mass.matrix() + hydro.added_mass_inf
        g = hydro.gravity
        body = BodyArrays(hydro.hydrostatic_stiffness.copy(), hydro.water_density * g * hydro.displaced_volume,
                          hydro.center_of_buoyancy.copy(), mass.mass * g, mass.center_of_mass.copy())
        quad = platform.additional_quadratic_damping if drag_model == "quadratic" else np.zeros((6, 6))
        extra = ExtraMatrices(platform.additional_preload.copy(), platform.additional_stiffness.copy(),
                              platform.additional_linear_damping.copy(), np.ascontiguousarray(quad))
        if drag_model == "members":
            if not platform.members:
                raise ModelError(f"platform {platform.name} has no members for Morison drag; "
                                 "use drag model 'quadratic' or 'none'")
            strips = DragStrips.from_members(platform.members, hydro.water_density, strip_length)
        else:
            strips = DragStrips.empty()
        wave_scale = wave_ramp_factor(np.arange(n_steps + 1) * dt, wave_ramp)
        strip_velocity = waves.velocity_series(strips.position, n_steps + 1, dt) if strips.n_strips \
            else np.zeros((n_steps + 1, 0, 3))
        strip_velocity *= wave_scale[:, None, None]
        if mooring_model == "quasi-static":
            if platform.mooring is None:
                raise ModelError(f"platform {platform.name} has no mooring lines")
            lines = QuasiStaticLines.from_system(platform.mooring, hydro.water_density, g)
        else:
            lines = QuasiStaticLines.empty()
        return PlatformModel(
            platform=platform, waves=waves, dt=dt, n_steps=n_steps, drag_model=drag_model,
            mooring_model=mooring_model, inv_mass=free_dof_inverse_mass(m_total, free_dofs), body=body,
            extra=extra,
            excitation=ExcitationComponents.build(hydro, waves),
            radiation=RadiationMemory.build(hydro, dt, radiation_memory),
            strips=strips, strip_velocity=np.ascontiguousarray(strip_velocity), lines=lines,
            wave_scale=wave_scale, free_dofs=tuple(free_dofs),
        )

    def packed(self) -> PlatformArrays:
        e, r, s, m = self.excitation, self.radiation, self.strips, self.lines
        return PlatformArrays(
            self.inv_mass, self.body, self.extra,
            ExcitationArrays(e.omega, e.kx, e.ky, e.phase, e.coeff_re, e.coeff_im, self.wave_scale),
            RadiationArrays(r.kernel, r.row, r.col, *r.by_force_row()),
            DragArrays(s.position, s.axis, s.section_a, s.section_b, s.coefficient, self.strip_velocity),
            (m.anchor, m.fairlead, m.properties))


def free_dof_inverse_mass(m_total: np.ndarray, free_dofs=DOF_NAMES) -> np.ndarray:
    """The (6, 6) matrix that maps the loads to the accelerations when only ``free_dofs``
    move: the inverse of M + A_inf's block over the free DOFs, zero in the rows and columns
    of the held ones (their constraint loads take up the coupling, so the free DOFs obey
    M_ff a_f = F_f). All six free: the inverse of the whole matrix."""
    for d in free_dofs:
        if d not in DOF_NAMES:
            raise ModelError(f"free_dofs must be among {', '.join(DOF_NAMES)}, got {d!r}")
    free = [DOF_NAMES.index(d) for d in free_dofs]
    if len(set(free)) != len(free):
        raise ModelError(f"free_dofs must be distinct, got {tuple(free_dofs)}")
    if len(free) == 6:
        return np.linalg.inv(m_total)
    inv = np.zeros((6, 6))
    if free:
        block = np.ix_(free, free)
        inv[block] = np.linalg.inv(m_total[block])
    return inv


class LoadWork(NamedTuple):
    """Work arrays of :func:`platform_loads`."""

    rot: np.ndarray          # (3, 3) platform rotation
    lines: np.ndarray        # (6,) mooring solver scratch
    tension: np.ndarray      # (n_lines,) fairlead tensions of the last evaluation [N]
    strips: np.ndarray       # (n_strips, 6) each drag strip's centre and force
    line_forces: np.ndarray  # (n_lines, 6) each line's fairlead and pull
    converged: np.ndarray    # (1,) bool: the lines of the last :func:`point_forces` converged


@njit
def load_work(n_lines: int, n_strips: int) -> LoadWork:
    return LoadWork(np.empty((3, 3)), np.empty(6), np.zeros(n_lines), np.zeros((n_strips, 6)),
                    np.zeros((n_lines, 6)), np.ones(1, np.bool_))


@njit
def platform_loads(step, y, platform, step_force, hv, work, force):
    """The total load (6,) on the platform for state y (xi, xi' first) at step ``step``.

    ``step_force`` holds the loads computed once per step: the radiation memory of the
    past velocities, the wave excitation (at the predicted position: the position
    changes by O(dt^5) between predictor and corrector) and the external load.
    ``work`` is a :class:`LoadWork` (its ``tension`` gets the fairlead tensions).
    Returns False if a mooring line failed to converge.
    """
    ok = point_forces(step, y, platform.drag, platform.mooring, hv, work)
    sum_platform_loads(y, platform, step_force, work, force)
    return ok


@njit
def point_forces(step, y, drag, mooring, hv, work):
    """The part of :func:`platform_loads` that costs: the platform's rotation, each drag
    strip's force and each mooring line's (its catenary solved, warm from ``hv``, the
    tensions into ``work.tension``), into ``work`` (:class:`LoadWork`); whether the lines
    converged. It needs only the state, so a threaded turbine step makes it for the
    prediction beside the rotor's stations (:func:`sum_platform_loads` adds it up after).
    ``drag``, ``mooring``: the platform's (:class:`PlatformArrays`)."""
    rot = work.rot
    q = y[:6]
    v = y[6:12]
    rotation_xyz(q[3], q[4], q[5], rot)
    morison_strip_forces(q, v, rot, drag.position, drag.axis, drag.section_a, drag.section_b, drag.coefficient,
                         drag.velocity[step], work.strips)
    return mooring_line_forces(q, rot, mooring[0], mooring[1], mooring[2], hv, work.tension, work.lines,
                               work.line_forces)


@njit
def sum_platform_loads(y, platform, step_force, work, force):
    """The total load (6,) of :func:`platform_loads` into ``force``, once
    :func:`point_forces` has made ``work``'s for the same state: the held loads, the
    hydrostatics and the weight, the extra matrices, the radiation's current term, then
    the strips' and the lines' forces in their order."""
    body, extra, rad = platform.body, platform.extra, platform.radiation
    q = y[:6]
    v = y[6:12]
    for i in range(6):
        force[i] = step_force[i]
    hydrostatic_gravity_force(q, work.rot, body.stiffness, body.buoyancy, body.center_of_buoyancy, body.weight,
                              body.center_of_mass, force)
    additional_matrix_force(q, v, extra.preload, extra.stiffness, extra.linear_damping, extra.quadratic_damping,
                            force)
    memory_force_add_current(rad.kernel, rad.row, rad.col, v, force)
    add_forces(work.strips, force)
    add_forces(work.line_forces, force)


@njit
def step_loads(t, step, y_pred, platform, vel_hist, head, external, out):
    """Loads held over one step: memory of past velocities + excitation + external."""
    hydro_held_loads(t, step, y_pred, platform.radiation, platform.excitation, vel_hist, head, out)
    for i in range(6):
        out[i] += external[i]


@njit
def hydro_held_loads(t, step, y_pred, rad, exc, vel_hist, head, out):
    """The hydrodynamic loads held over one step, written into ``out`` (6,): the radiation
    memory of the past velocities, then the wave excitation at the predicted position.
    They need only the prediction, not the rotor's loads (a threaded turbine step
    computes them beside the rotor's stations). ``rad``, ``exc``: the platform's
    :class:`RadiationArrays` and :class:`ExcitationArrays`."""
    memory_force_history(rad.kernel, rad.row, rad.col, rad.row_kernel, rad.row_col, vel_hist, head, out)
    excitation_force(t, y_pred[0], y_pred[1], exc.omega, exc.kx, exc.ky, exc.phase, exc.coeff_re, exc.coeff_im,
                     exc.scale[step], out)


@njit
def _derivative(y, force, inv_mass, f):
    for i in range(6):
        f[i] = y[6 + i]
        acc = 0.0
        for j in range(6):
            acc += inv_mass[i, j] * force[j]
        f[6 + i] = acc


class StepWork(NamedTuple):
    """Work arrays of one time step of any loop (:func:`step_work`)."""

    y_pred: np.ndarray       # (n_state,) predicted state
    y_new: np.ndarray        # (n_state,) corrected state
    f_pred: np.ndarray       # (n_state,) derivative at the prediction
    f_new: np.ndarray        # (n_state,) derivative at the correction
    held: np.ndarray         # (6,) loads held over the step (memory, excitation, external, rotor)
    force: np.ndarray        # (6,) total load on the platform
    rotor_force: np.ndarray  # (6,) the rotor's load on the platform (turbine loops)
    rates: np.ndarray        # (n_state - 12,) derivatives of the states past the platform's, held over the step
    loads: LoadWork


def step_work(n_state: int, n_lines: int, n_strips: int) -> StepWork:
    return StepWork(np.empty(n_state), np.empty(n_state), np.empty(n_state), np.empty(n_state), np.zeros(6),
                    np.zeros(6), np.zeros(6), np.zeros(n_state - 12), load_work(n_lines, n_strips))


@njit(inline="always")
def correct_step(n, dt, state, platform, work, predicted_points=False):
    """The rest of the ABM4 step n -> n + 1 of every loop, once ``work.y_pred`` holds the
    prediction and ``work.held`` the loads held over the step: loads at the prediction,
    corrector, loads at the correction, then the derivative history, the state and the
    radiation ring buffer advance. The states past the platform's 12 (the rotor speed)
    take the derivatives ``work.rates``. ``predicted_points``: :func:`point_forces` of
    the prediction is in ``work.loads`` already. Returns whether the mooring converged."""
    y, f_hist, vel_hist, hv, counters = state
    n_hist, head = counters[0], counters[1]
    y_pred, y_new, f_pred, f_new, held, force, _, rates, loads = work
    if predicted_points:
        ok = loads.converged[0]
    else:
        ok = point_forces(n + 1, y_pred, platform.drag, platform.mooring, hv, loads)
    sum_platform_loads(y_pred, platform, held, loads, force)
    _derivative(y_pred, force, platform.inv_mass, f_pred)
    for i in range(rates.size):
        f_pred[12 + i] = rates[i]
    abm_correct(y, f_pred, f_hist, n_hist, dt, AM, y_new)
    ok = ok and platform_loads(n + 1, y_new, platform, held, hv, loads, force)
    _derivative(y_new, force, platform.inv_mass, f_new)
    for i in range(rates.size):
        f_new[12 + i] = rates[i]
    push_history(f_hist, f_new)
    counters[0] = min(n_hist + 1, HISTORY)
    for i in range(y.size):
        y[i] = y_new[i]
    for i in range(6):
        vel_hist[head, i] = y[6 + i]
    counters[1] = (head + 1) % vel_hist.shape[0]
    return ok


@njit(inline="always")
def platform_status(y, mooring_ok):
    """0 ok, 1 non-finite or runaway platform state, 2 a mooring line failed."""
    for i in range(6):
        if not (abs(y[i]) < RUNAWAY[i]) or not np.isfinite(y[6 + i]):
            return 1
    return 0 if mooring_ok else 2


class PlatformRecords(NamedTuple):
    """What :func:`platform_loop` records at every step."""

    y: np.ndarray        # (n_steps + 1, 12) state
    tension: np.ndarray  # (n_steps + 1, n_lines) fairlead tensions [N]
    force: np.ndarray    # (n_steps + 1, 6) total load on the platform [N, N m]


@njit
def platform_loop(first, last, dt, state, platform, external, work, records):
    """Advance steps first -> last (exclusive end index of states) of the platform alone,
    recording y, fairlead tensions and the total load at each new step. Returns (steps
    done, status) with status 0 ok, 1 non-finite or runaway state, 2 mooring failure;
    ``state`` (:class:`PlatformState`) is updated; ``work`` is a :class:`StepWork` for
    12 states."""
    state, platform, external = borrowed(state), borrowed(platform), borrowed(external)  # no reference counts
    work, records = borrowed(work), borrowed(records)
    y, f_hist, vel_hist = state.y, state.f_hist, state.vel_hist
    counters = state.counters
    tension, force = work.loads.tension, work.force
    status = 0
    done = last - first
    for n in range(first, last):
        abm_predict(y, f_hist, counters[0], dt, AB, work.y_pred)
        step_loads((n + 1) * dt, n + 1, work.y_pred, platform, vel_hist, counters[1], external[n + 1], work.held)
        ok = correct_step(n, dt, state, platform, work)
        for i in range(12):
            records.y[n + 1, i] = y[i]
        for i in range(tension.size):
            records.tension[n + 1, i] = tension[i]
        for i in range(6):
            records.force[n + 1, i] = force[i]
        status = platform_status(y, ok)
        if status != 0:
            done = n + 1 - first
            break
    return done, status


@njit
def platform_initial_loads(y, platform, external, hv, force):
    """Loads at t = 0 (no radiation memory yet), for the first derivative. Returns
    (mooring converged, fairlead tensions)."""
    work = load_work(platform.mooring[0].shape[0], platform.drag.coefficient.shape[0])
    held = np.zeros(6)
    exc = platform.excitation
    excitation_force(0.0, y[0], y[1], exc.omega, exc.kx, exc.ky, exc.phase, exc.coeff_re, exc.coeff_im,
                     exc.scale[0], held)
    for i in range(6):
        held[i] += external[i]
    return platform_loads(unliteral(0), y, platform, held, hv, work, force), work.tension  # the loops' own version


class PlatformIntegrator:
    """Steps a :class:`PlatformModel` in time; the compiled loop does the work.

    ``advance(k)`` runs k steps with the external force table; ``step(external)`` runs
    one step with an external load given now (the Python-stepped path used by MoorDyn
    and by Python hooks).
    """

    def __init__(self, model: PlatformModel, q0=None, v0=None, external_force=None):
        self.model = model
        n = model.n_steps
        self.y = np.zeros(12)
        if q0 is not None:
            self.y[:6] = q0
        if v0 is not None:
            self.y[6:] = v0
        self.external = np.zeros((n + 1, 6)) if external_force is None else \
            np.ascontiguousarray(np.broadcast_to(external_force, (n + 1, 6)), float).copy()
        self.packed = model.packed()
        self.records = PlatformRecords(np.full((n + 1, 12), np.nan), np.full((n + 1, model.lines.n_lines), np.nan),
                                       np.full((n + 1, 6), np.nan))
        self.states, self.tensions, self.loads = self.records  # what the loop fills in
        self.state = platform_state(self.y, model)
        self.work = step_work(12, model.lines.n_lines, model.strips.n_strips)
        force = np.zeros(6)
        ok, tension = platform_initial_loads(self.y, self.packed, self.external[0], self.state.hv, force)
        if not ok:
            raise SimulationUnstable("mooring did not converge at the initial pose", 0.0, self.y.copy())
        f0 = np.zeros(12)
        _derivative(self.y, force, self.packed.inv_mass, f0)
        push_history(self.state.f_hist, f0)
        self.state.counters[0] = 1
        self.step_index = 0
        self.states[0] = self.y
        self.tensions[0] = tension
        self.loads[0] = force

    @property
    def f_hist(self) -> np.ndarray:
        return self.state.f_hist

    @property
    def n_hist(self) -> int:
        return int(self.state.counters[0])

    @property
    def time(self) -> float:
        return self.step_index * self.model.dt

    def advance(self, n_steps: int | None = None) -> None:
        last = self.model.n_steps if n_steps is None else min(self.step_index + n_steps, self.model.n_steps)
        done, status = platform_loop(self.step_index, last, self.model.dt, self.state, self.packed, self.external,
                                     self.work, self.records)
        self.step_index += done
        if status:
            what = "non-finite or runaway platform state" if status == 1 else "a mooring line failed to converge"
            raise SimulationUnstable(f"simulation unstable at t = {self.time:.3f} s: {what}; "
                                     f"{describe_state(self.y[:6])}", self.time, self.y.copy())

    def predict(self) -> np.ndarray:
        """The predicted state at the next step (what the corrector will start from);
        a time-marching load model such as MoorDyn is stepped to it."""
        y_pred = np.empty(12)
        abm_predict(self.y, self.f_hist, self.n_hist, self.model.dt, AB, y_pred)
        return y_pred

    def step(self, external: np.ndarray | None = None) -> None:
        if external is not None:
            self.external[self.step_index + 1] = external
        self.advance(1)
