"""The floating turbine in the time domain: Eq. (1) with the hydrodynamic and mooring
loads of Section 2.1 and the rotor loads of Section 2.2, Eq. (9) for the rotor speed,
and the controller of Section 2.3 with its platform-motion feedback (Eqs. 21-31), in
one compiled loop.

State y = (xi, xi', Omega) (13,). One step t_n -> t_{n+1}, on the step contract of
:mod:`fowtsim.sim.integrators` (ABM4, PECE), with the commands (beta_n, tau_n) of the
controller held over the step:

1. P: predict y to t_{n+1};
2. the rotor at the predicted state: sector poses and velocities, wind at the moving
   sectors minus their velocity, BEMT at (Omega, beta_n) -- once per step, like the wave
   excitation (the predicted and corrected states differ by O(dt^5));
3. its loads on the platform (times the thrust ramp) join the loads held over the step
   (radiation memory of past velocities, excitation at the instantaneous position);
4. E: hydrostatics, radiation, drag and mooring at the predicted state; Omega' =
   (tau_a - G tau_g,n) / I_r;
5. C, E: correct, loads at the corrected state, history;
6. the controller at t_{n+1} measures Omega_{n+1}, the wind signal (HHwind or RAwind of
   the free wind) and the hub fore-aft velocity (the exact one, xi_1' + w x r_hub; the
   paper's Eq. 23 is its small-angle form) and sets (beta_{n+1}, tau_{n+1}).

The paper's controller runs inside the compiled loop; ROSCO, a user's controller or
MoorDyn lines step the same compiled step from Python.
"""

from __future__ import annotations

import threading
import time as _time
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np
import xarray as xr

from fowtsim._numerics import (atomic_load, atomic_store, borrowed, compare_exchange, dispatch_on_first, fetch_add,
                              njit, prange, unliteral, wait_pass)
from fowtsim.aero.dynamic_inflow import MODE_QUASI_STEADY, inflow_tau1
from fowtsim.aero.rotor import (DiskArrays, ParallelDiskArrays, RotorDisk, disk_loads_solved, solve_one_station,
                               store_station_loads)
from fowtsim.aero.steady import shaft_to_inertial
from fowtsim.aero.unsteady_airfoil import MODE_STEADY
from fowtsim.control import controller as ck
from fowtsim.control.interface import Measurements, as_controller
from fowtsim.control.strategies import PaperController
from fowtsim.errors import ModelError, SimulationError
from fowtsim.model.platform import DOF_NAMES
from fowtsim.model.turbine import Turbine
from fowtsim.sim.drivers import platform_dataset, static_equilibrium
from fowtsim.sim.integrators import AB, abm_predict, push_history
from fowtsim.sim.platform import (PlatformModel, PlatformState, SimulationUnstable, StepWork, _derivative,
                                  correct_step, describe_state, hydro_held_loads, platform_initial_loads,
                                  platform_state, platform_status, point_forces, step_work, wave_ramp_factor)
from fowtsim.sim.control import compiled_controller, controller_command, current_commands
from fowtsim.sim.rotor import (Drivetrain, body_sector_points, check_wind_signal, record_rotor, rotor_aero_step,
                               hub_wind_and_disk_average, rotor_after_loads, rotor_arrays, rotor_platform_loads,
                               pose_points, rotor_frame, rotor_pose, station_inflow)
from fowtsim.sim.state import C_WIND_OP, FLOATING_ROTOR_CHANNELS as ROTOR_CHANNELS, LOOP_STATUS
from fowtsim.sim.state import N_ROTOR_RECORD, N_TURBINE_STATE as N_STATE, OMEGA, PLATFORM_CHANNELS, ROTOR_LOAD_CHANNELS
from fowtsim.sim.state import PLATFORM_ACCELERATION_CHANNELS, channel_variables, rotor_channels
from fowtsim.sim.structure import body_accelerations, structural_channels
from fowtsim.wind.field import SampleWork, WindField

MAX_ROTOR_SPEED = 10.0  # rad/s: beyond this the rotor has run away
PARALLEL_REGIONS = ("loop", "step")  # FloatingTurbine.parallel_region


class Forcing(NamedTuple):
    """Loads given for every step."""

    external: np.ndarray     # (n_steps + 1, 6) external load on the reference point [N, N m]
    thrust_ramp: np.ndarray  # (n_steps + 1,) factor on the rotor's loads on the platform [-]


class Records(NamedTuple):
    """The recorded channels, one row per step."""

    y: np.ndarray        # (n_steps + 1, N_STATE) state
    rotor: np.ndarray    # (n_steps + 1, N_ROTOR_RECORD) rotor record (fowtsim.sim.state.ROTOR_CHANNELS), SI
    tension: np.ndarray  # (n_steps + 1, n_lines) fairlead tensions [N]
    acc: np.ndarray      # (n_steps + 1, 6) platform accelerations (the derivative at the corrected state)


@njit(inline="always")  # called with the whole RotorArrays: a call level more cost 15 % of a step
def floating_rotor(t, y, pitch, torque, scale, warm, rotor, gear, rotor_force):
    """Rotor pose, inflow and BEMT for state y at time t; writes the rotor's loads on the
    platform ``rotor_force`` (6,) and returns (HHwind, RAwind, hub fore-aft velocity).
    ``warm``: start the BEMT from the previous step's solution; ``rotor``:
    :class:`fowtsim.sim.rotor.RotorArrays`."""
    kin = rotor.kinematics
    rotor_pose(y[:6], y[6:12], rotor.geometry, kin)
    hh, ra = rotor_aero_step(t, y[OMEGA], pitch, unliteral(warm), rotor)  # one version for a warm and a cold step
    rotor_platform_loads(rotor.work.hub, gear * torque, kin.rot, kin.hub_xyz, y[:6], scale, rotor_force)
    return hh, ra, kin.hub_vel[0]


@njit(parallel=True)
def stations_beside_held_loads(grid, q, v, body_points, platform_rot, sector_xyz, sector_vel, rot, wind_in, offsets,
                               weights, wind, omega, pitch, disk, memory, t, step, y_pred, rad, exc, vel_hist, head,
                               held, drag, mooring, hv, loads, claims, terms):
    """The rotor's stations (their sector points posed, :func:`fowtsim.sim.rotor.pose_points`
    at pose q and rates v, their wind, :func:`fowtsim.sim.rotor.station_inflow`, each
    thread's block of stations in one pass first, then their warm BEMT and, with ``terms``,
    their loads, :func:`fowtsim.aero.rotor.store_station_loads`)
    and the platform's loads that need only the prediction ``y_pred`` (the hydrodynamic
    held loads, :func:`hydro_held_loads`, into ``held``; the drag strips' and the mooring
    lines' forces, :func:`fowtsim.sim.platform.point_forces`, into ``loads``, the lines
    warm from ``hv``) on the disk's threads at once; returns the residual evaluations. Each
    station writes only its own points, rows and scratch slab and the platform's part only
    ``held``, ``hv`` and ``loads``: the same numbers whichever thread computes them.

    The first thread makes the platform's part, then takes stations from the hub up; the
    others take them from the tip down. A thread claims each station as it becomes free
    (``claims[0]``, the stations claimed, counted up by :func:`fowtsim._numerics.fetch_add`;
    ``claims[1]``, those taken from the tip), so at the region's end no thread waits for
    another longer than one station (unless the platform's part outlasts all the other
    threads' stations, which takes many threads), whatever the case, the host or a thread's
    late start, and a thread keeps
    nearly the same stations (and their memory in its cache) from step to step. Claiming
    replaced a share-out moved one station a step from the threads' timed cycles: the
    thread that finished first waited at the region's end for 5 % of the step (2026-12-22)."""
    reset_claims(claims, disk.threads)
    n_eval = 0
    for packet in prange(disk.threads):
        # a signed index (prange's is unsigned), and the team's lead a variable 0: one
        # compiled packet for the three callers
        n_eval += packet_stations(np.int64(packet), grid, q, v, body_points, platform_rot, sector_xyz, sector_vel,
                                  rot, wind_in, offsets, weights, wind, omega, pitch, disk, memory, t, step, y_pred,
                                  rad, exc, vel_hist, head, held, drag, mooring, hv, loads, claims, terms)
    return n_eval


@njit(inline="always")
def reset_claims(claims, threads):
    """No station claimed, no block of stations sampled (``claims`` of
    :func:`packet_stations` for ``threads`` threads)."""
    claims[0] = 0
    claims[1] = 0
    for b in range(threads):
        claims[2 + b] = 0


@njit  # not inlined: numba inlines no call with this many arguments into a parallel loop
def packet_stations(packet, grid, q, v, body_points, platform_rot, sector_xyz, sector_vel, rot, wind_in, offsets,
                    weights, wind, omega, pitch, disk, memory, t, step, y_pred, rad, exc, vel_hist, head, held, drag,
                    mooring, hv, loads, claims, terms):
    """What thread ``packet`` of :func:`stations_beside_held_loads` does (the arguments are
    its own; ``claims`` reset): its block of stations posed and sampled, the first thread
    the platform's part, then stations claimed until none is left. Returns the residual
    evaluations of the stations it solved."""
    n_r = disk.r.shape[0]
    n_t = disk.e_t.shape[0]
    n_blocks = disk.threads
    if packet != 0 and atomic_load(claims, 0) >= n_r:
        return 0  # a late start: every station is taken, and those of its block were sampled by their claimers
    n_eval = 0
    # the thread's own block of stations (the first thread's at the hub) posed and
    # sampled in one pass first: one station's 36 points a call overlapped their
    # gathers less (about 150 ns a station more, 2026-12-25)
    lo = packet * n_r // n_blocks
    hi = (packet + 1) * n_r // n_blocks
    pose_points(lo * n_t, hi * n_t, q, v, body_points, platform_rot, sector_xyz, sector_vel)
    station_inflow(lo, hi, t, grid, sector_xyz, sector_vel, rot, wind_in,
                   SampleWork(offsets[lo * n_t:hi * n_t], weights[:, lo * n_t:hi * n_t]), wind)
    fetch_add(claims, 2 + packet, 1)  # published after its writes (a sequentially consistent add)
    if packet == 0:
        hydro_held_loads(t, step, y_pred, rad, exc, vel_hist, head, held)
        loads.converged[0] = point_forces(step, y_pred, drag, mooring, hv, loads)
    from_hub = 0
    while fetch_add(claims, 0, 1) < n_r:
        if packet == 0:
            i = from_hub
            from_hub += 1
        else:
            i = n_r - 1 - fetch_add(claims, 1, 1)
        owner = 0  # the block station i is in: block b starts at b n_r // n_blocks
        while (owner + 1) * n_r // n_blocks <= i:
            owner += 1
        if owner != packet and fetch_add(claims, 2 + owner, 0) == 0:
            # its block's thread has not sampled it yet (a late start, or numba running
            # the packets one after another): pose and sample it here, never wait. The
            # block's thread may be writing the same points meanwhile: the same values,
            # and the interpolation's scratch is this station's own (the block's reuses
            # a row of its weights for the time coordinate before it writes the weight)
            pose_points(i * n_t, (i + 1) * n_t, q, v, body_points, platform_rot, sector_xyz, sector_vel)
            station_inflow(i, i + 1, t, grid, sector_xyz, sector_vel, rot, wind_in,
                           SampleWork(np.empty(n_t, np.int64), np.empty((5, n_t))), wind)
        n_eval += solve_one_station(i, i, wind, omega, pitch, disk, memory, True)
        if terms:
            store_station_loads(i, disk, memory.sectors, memory.work)
    return n_eval


def rotor_and_held_loads(stations, t, step, y_pred, pitch, torque, scale, rotor, gear, rotor_force, platform, state,
                         held, loads):
    """Steps 2-3 of a turbine step at the prediction ``y_pred``: the rotor (warm; its loads
    on the platform into ``rotor_force``, as :func:`floating_rotor`) and the hydrodynamic
    held loads (into ``held``); returns (HHwind, RAwind, hub fore-aft velocity, whether
    the prediction's :func:`fowtsim.sim.platform.point_forces` are in ``loads``).
    ``stations`` is ``rotor.disk`` or a :class:`StationTeam`: a threaded disk
    (:class:`ParallelDiskArrays`) or a team computes the held loads and the prediction's
    point forces beside its stations, the same numbers as one after the other. Compiled
    code only."""
    raise NotImplementedError("compiled code only")


def _rotor_then_held_loads(stations, t, step, y_pred, pitch, torque, scale, rotor, gear, rotor_force, platform, state,
                           held, loads):
    hh, ra, xdot = floating_rotor(t, y_pred, pitch, torque, scale, True, rotor, gear, rotor_force)
    hydro_held_loads(t, step, y_pred, platform.radiation, platform.excitation, state.vel_hist, state.counters[1],
                     held)
    return hh, ra, xdot, False


def _rotor_beside_held_loads(stations, t, step, y_pred, pitch, torque, scale, rotor, gear, rotor_force, platform, state,
                             held, loads):
    kin, work = rotor.kinematics, rotor.work
    sample = work.sector_sample
    omega, q, v, terms = _rotor_before_stations(y_pred, rotor)
    solved = stations_beside_held_loads(rotor.wind, q, v, rotor.geometry.body_points, kin.platform_rot,
                                        kin.sector_xyz, kin.sector_vel, kin.rot, work.wind_in, sample.offsets,
                                        sample.weights, work.wind_shaft, omega, pitch, stations, rotor.memory, t, step,
                                        y_pred, platform.radiation, platform.excitation, state.vel_hist,
                                        state.counters[1], held, platform.drag, platform.mooring, state.hv, loads,
                                        work.claims, terms)
    return _rotor_after_stations(t, y_pred, pitch, torque, scale, rotor, gear, rotor_force, solved, terms)


@njit(inline="always")
def _rotor_before_stations(y_pred, rotor):
    """The rotor's frame at the prediction (its sector points are posed beside their
    stations' solves); returns (Omega, q, v, whether the stations make their loads)."""
    rotor_frame(y_pred[:6], y_pred[6:12], rotor.geometry, rotor.kinematics)
    return y_pred[OMEGA], y_pred[:6], y_pred[6:12], _terms_beside_solves(rotor)


@njit(inline="always")
def _terms_beside_solves(rotor):
    # the quasi-steady rotor's loads are its BEMT's own: their terms are made beside each
    # station's solve (with dynamic inflow or the unsteady airfoil they come after it)
    return rotor.inflow.mode == MODE_QUASI_STEADY and rotor.airfoil.mode == MODE_STEADY


@njit(inline="always")
def _rotor_after_stations(t, y_pred, pitch, torque, scale, rotor, gear, rotor_force, solved, terms):
    kin, work = rotor.kinematics, rotor.work
    omega = y_pred[OMEGA]
    hh, ra = hub_wind_and_disk_average(t, rotor)
    disk_loads_solved(t, work.wind_shaft, omega, pitch, rotor.disk, rotor.memory, rotor.inflow, rotor.airfoil, True,
                      work.hub, solved, terms)
    rotor_after_loads(t, omega, True, rotor)
    rotor_platform_loads(work.hub, gear * torque, kin.rot, kin.hub_xyz, y_pred[:6], scale, rotor_force)
    return hh, ra, kin.hub_vel[0], True


class StationTeam(NamedTuple):
    """The threads of :func:`floating_loop_team`: for a whole chunk of steps, the lead
    runs the steps and the others (the helpers, :func:`team_helper`) wait, each on its own
    slot, for the stations of each step. Slots of ``sync`` (int64), for helper h
    (1..threads-1), at
    ``TEAM_SLOTS h``: its step's state (``4 k + 1``: step k's stations open, ``+ 2``: it
    joined them, ``+ 3``: the lead closed them without it; -1: stop), the last step it
    finished, its residual evaluations in that step, the steps of the chunk it solved
    stations in. ``values``: the step's time [s] and blade pitch [rad]."""

    sync: np.ndarray
    values: np.ndarray
    threads: int


TEAM_SLOTS = 8  # a helper's slots a cache line apart: its waiting reads share no line with another's
TEAM_OPEN, TEAM_JOINED, TEAM_CLOSED, TEAM_STOP = 1, 2, 3, -1


def station_team(threads: int) -> StationTeam:
    """The shared slots of a :class:`StationTeam` of ``threads`` threads."""
    return StationTeam(np.zeros(TEAM_SLOTS * threads, np.int64), np.zeros(2), int(threads))


def reset_team(team: StationTeam) -> None:
    """Every helper's slots as at the start of a chunk: no step open, none finished."""
    team.sync[:] = 0
    team.sync[TEAM_SLOTS + 1::TEAM_SLOTS] = -1


def _rotor_with_team(stations, t, step, y_pred, pitch, torque, scale, rotor, gear, rotor_force, platform, state, held,
                     loads):
    team = stations
    kin, work = rotor.kinematics, rotor.work
    sample = work.sector_sample
    omega, q, v, terms = _rotor_before_stations(y_pred, rotor)
    claims, sync = work.claims, team.sync
    # no helper is in the stations now (each one that joined the last step has finished
    # it): the claims and the step's values are set before the stations open
    reset_claims(claims, team.threads)
    team.values[0] = t
    team.values[1] = pitch
    for h in range(1, team.threads):
        atomic_store(sync, TEAM_SLOTS * h, 4 * step + TEAM_OPEN)
    solved = packet_stations(unliteral(0), rotor.wind, q, v, rotor.geometry.body_points, kin.platform_rot,
                             kin.sector_xyz, kin.sector_vel, kin.rot, work.wind_in, sample.offsets, sample.weights,
                             work.wind_shaft, omega, pitch, rotor.disk, rotor.memory, t, step, y_pred,
                             platform.radiation, platform.excitation, state.vel_hist, state.counters[1], held,
                             platform.drag, platform.mooring, state.hv, loads, claims, terms)
    # every station is claimed; a helper that joined may still solve its last ones, one
    # that did not is shut out of this step (it will have touched nothing)
    for h in range(1, team.threads):
        slot = TEAM_SLOTS * h
        if compare_exchange(sync, slot, 4 * step + TEAM_OPEN, 4 * step + TEAM_CLOSED) == 4 * step + TEAM_JOINED:
            passes, since = 0, 0
            while atomic_load(sync, slot + 1) != step:
                since = wait_pass(passes, since)
                passes += 1
            solved += sync[slot + 2]
    return _rotor_after_stations(t, y_pred, pitch, torque, scale, rotor, gear, rotor_force, solved, terms)


@njit(nogil=True)
def team_helper(h, team, platform, state, rotor, work):
    """Helper h of a :class:`StationTeam` (on a thread of its own, the GIL released): joins
    each step's stations its lead (:func:`floating_loop_team`) opens, until the lead stops
    it."""
    kin, rwork = rotor.kinematics, rotor.work
    sample = rwork.sector_sample
    sync = team.sync
    slot = TEAM_SLOTS * h
    y_pred = work.y_pred
    terms = _terms_beside_solves(rotor)
    passes, since = 0, 0
    while True:
        s = atomic_load(sync, slot)
        if s < 0:
            return
        if s % 4 != TEAM_OPEN or compare_exchange(sync, slot, s, s + (TEAM_JOINED - TEAM_OPEN)) != s:
            # between two steps' stations (some 10 us) a pause loop; a longer wait (the lead
            # in Python between chunks, or descheduled) yields the processor
            since = wait_pass(passes, since)
            passes += 1
            continue
        passes, since = 0, 0
        step = s // 4
        t, pitch = team.values[0], team.values[1]
        n_eval = packet_stations(h, rotor.wind, y_pred[:6], y_pred[6:12], rotor.geometry.body_points, kin.platform_rot,
                                 kin.sector_xyz, kin.sector_vel, kin.rot, rwork.wind_in, sample.offsets,
                                 sample.weights, rwork.wind_shaft, y_pred[OMEGA], pitch, rotor.disk, rotor.memory, t,
                                 step, y_pred, platform.radiation, platform.excitation, state.vel_hist,
                                 state.counters[1], work.held, platform.drag, platform.mooring, state.hv, work.loads,
                                 rwork.claims, terms)
        sync[slot + 2] = n_eval
        if n_eval > 0:
            sync[slot + 3] += 1  # read once the chunk's helpers have stopped
        atomic_store(sync, slot + 1, step)


dispatch_on_first(rotor_and_held_loads, {DiskArrays: _rotor_then_held_loads,
                                         ParallelDiskArrays: _rotor_beside_held_loads,
                                         StationTeam: _rotor_with_team}, inline="always")


@njit
def floating_step(n, dt, state, pitch, torque, forcing, platform, rotor, drive, work, rec, stations):
    """Advance the floating turbine from step n to n + 1 with the commands (pitch, torque)
    held; records row n + 1 into ``rec`` (:class:`Records`) and updates ``state``
    (:class:`fowtsim.sim.platform.PlatformState`). ``stations``: who solves the rotor's
    stations, ``rotor.disk`` (on its threads) or the :class:`StationTeam` of the loop
    calling. Returns (status, HHwind, RAwind, hub fore-aft velocity), status 0 ok, 1
    platform runaway, 2 mooring failure, 3 rotor runaway."""
    y, f_hist, counters = state.y, state.f_hist, state.counters
    inertia, gear, efficiency = drive
    tension = work.loads.tension
    rotor_force = work.rotor_force
    hub = rotor.work.hub
    t_next = (n + 1) * dt
    abm_predict(y, f_hist, counters[0], dt, AB, work.y_pred)
    hh, ra, xdot, points = rotor_and_held_loads(stations, t_next, n + 1, work.y_pred, pitch, torque,
                                                forcing.thrust_ramp[n + 1], rotor, gear, rotor_force, platform,
                                                state, work.held, work.loads)
    external = forcing.external[n + 1]
    for i in range(6):
        rotor_force[i] += external[i]
    for i in range(6):
        work.held[i] += rotor_force[i]
    work.rates[0] = (hub[3] - gear * torque) / inertia  # Eq. (9), the commands held over the step
    ok = correct_step(n, dt, state, platform, work, points)
    _record(n + 1, y, pitch, torque, efficiency, gear, rotor, hh, ra, xdot, rec)
    for i in range(tension.size):
        rec.tension[n + 1, i] = tension[i]
    for i in range(6):
        rec.acc[n + 1, i] = state.f_hist[0, 6 + i]
    status = platform_status(y, ok)
    if status == 0 and (not np.isfinite(hub[3]) or not (0.0 < y[OMEGA] < MAX_ROTOR_SPEED)):
        status = 3
    return status, hh, ra, xdot


@njit
def _record(k, y, pitch, torque, efficiency, gear, rotor, hh, ra, xdot, rec):
    for i in range(N_STATE):
        rec.y[k, i] = y[i]
    record_rotor(k, y[OMEGA], pitch, torque, efficiency, gear, rotor.work, hh, ra, xdot, inflow_tau1(rotor.inflow),
                 rec.rotor)


@njit
def floating_loop(first, last, dt, state, forcing, platform, rotor, drive, work, rec, controller, hub_signal_weight):
    """Steps first -> last with a compiled controller in the loop (the paper's
    :class:`ControllerArrays` or ROSCO's :class:`RoscoArrays`: see :mod:`fowtsim.sim.control`).
    Returns (steps done, status); status 4: the controller failed, 5: it commanded a
    non-finite pitch or torque."""
    return _steps(first, last, dt, state, forcing, platform, rotor, drive, work, rec, controller, hub_signal_weight,
                  rotor.disk)


@njit(nogil=True)
def floating_loop_team(first, last, dt, state, forcing, platform, rotor, drive, work, rec, controller,
                       hub_signal_weight, team):
    """:func:`floating_loop` for a threaded disk whose stations a :class:`StationTeam`
    solves: this thread (the lead) runs the steps; each helper, on a thread of its own
    running :func:`team_helper` for the call, joins every step's stations (the threaded
    step of :func:`stations_beside_held_loads`) and waits between them; stops the helpers
    at the end. The lead never waits for a helper that has not joined a step, so a helper
    that starts late, or never, changes nothing but the time. The same numbers as
    :func:`floating_loop`."""
    done, status = _steps(first, last, dt, state, forcing, platform, rotor, drive, work, rec, controller,
                          hub_signal_weight, team)
    for h in range(1, team.threads):
        atomic_store(team.sync, TEAM_SLOTS * h, TEAM_STOP)
    return done, status


@njit
def _steps(first, last, dt, state, forcing, platform, rotor, drive, work, rec, controller, hub_signal_weight,
           stations):
    # the caller holds the arrays for the call: the step's bindings of them (some 3600 a
    # step) then cost no atomic reference counts
    state, forcing, platform, rotor = borrowed(state), borrowed(forcing), borrowed(platform), borrowed(rotor)
    work, rec, controller = borrowed(work), borrowed(rec), borrowed(controller)
    cmd = np.zeros(4)
    y, f_hist = state.y, state.f_hist
    apex_height = rotor.geometry.apex_body[2]
    for n in range(first, last):
        pitch, torque = current_commands(controller)
        status, hh, ra, xdot = floating_step(n, dt, state, pitch, torque, forcing, platform, rotor, drive, work, rec,
                                             stations)
        if status != 0:
            return n + 1 - first, status
        signal = hub_signal_weight * hh + (1.0 - hub_signal_weight) * ra
        # ROSCO's floating feedback reads the nacelle accelerations (the newest derivative)
        acc = f_hist[0]
        if controller_command(controller, (n + 1) * dt, y[OMEGA], signal, xdot, acc[6] + apex_height * acc[10],
                              acc[10], cmd) < 0:
            return n + 1 - first, 4
        if not (np.isfinite(cmd[0]) and np.isfinite(cmd[1])):
            return n + 1 - first, 5  # caught where it appears, before the rotor takes it
        rec.rotor[n + 1, C_WIND_OP] = cmd[2]
    return last - first, 0


@njit
def floating_initial(state, pitch, torque, forcing, platform, rotor, drive, rec, f0):
    """Rotor (cold BEMT) and platform loads at t = 0; the first derivative ``f0`` and row 0.
    Returns (ok, HHwind, RAwind, hub fore-aft velocity)."""
    y, hv = state.y, state.hv
    inertia, gear, efficiency = drive
    rotor_force = np.zeros(6)
    hh, ra, xdot = floating_rotor(0.0, y, pitch, torque, forcing.thrust_ramp[0], False, rotor, gear, rotor_force)
    external = forcing.external[0]
    for i in range(6):
        rotor_force[i] += external[i]
    force = np.zeros(6)
    ok, tension = platform_initial_loads(y, platform, rotor_force, hv, force)
    hub = rotor.work.hub
    _derivative(y, force, platform.inv_mass, f0)
    f0[OMEGA] = (hub[3] - gear * torque) / inertia
    _record(unliteral(0), y, pitch, torque, efficiency, gear, rotor, hh, ra, xdot, rec)
    for i in range(tension.size):
        rec.tension[0, i] = tension[i]
    for i in range(6):
        rec.acc[0, i] = f0[6 + i]
    return ok, hh, ra, xdot


class RotorOnPlatform:
    """The rotor's geometry in the platform frame and its packing for the compiled step."""

    def __init__(self, turbine: Turbine, disk: RotorDisk, wind: WindField):
        rotor = turbine.rotor
        wind.check_covers(0.0, rotor.hub_height, rotor.tip_radius)
        self.turbine, self.disk, self.wind = turbine, disk, wind
        self.shaft_body = shaft_to_inertial(rotor.shaft_tilt)
        self.apex_body = np.array([rotor.apex_offset[0], 0.0, rotor.hub_height])
        self.body_points = body_sector_points(disk.sector_positions(), self.shaft_body, self.apex_body)

    def arrays(self):
        """Fresh :class:`fowtsim.sim.rotor.RotorArrays` (cold BEMT memory)."""
        return rotor_arrays(self.disk, self.wind, self.shaft_body, self.apex_body)

    def drivetrain(self) -> Drivetrain:
        drive = self.turbine.drivetrain
        return Drivetrain(float(self.turbine.rotor_inertia), float(drive.gearbox_ratio),
                          float(drive.generator_efficiency))

    def loads_at(self, q: np.ndarray, v: np.ndarray | None, rotor_speed: float, pitch: float,
                 torque: float, time: float = 0.0) -> RotorLoads:
        """The rotor at platform pose q with rates v (default at rest) at ``time``: its loads
        on the platform, the hub loads in the shaft frame, HHwind, RAwind and the hub
        fore-aft velocity; a cold BEMT solve."""
        rotor = self.arrays()
        y = np.zeros(N_STATE)
        y[:6] = q
        if v is not None:
            y[6:12] = v
        y[OMEGA] = rotor_speed
        out = np.zeros(6)
        hh, ra, xdot = floating_rotor(float(time), y, float(pitch), float(torque), 1.0, False, rotor,
                                      self.drivetrain().gear, out)
        return RotorLoads(platform=out, hub=rotor.work.hub.copy(), hub_wind=hh, rotor_average_wind=ra,
                          hub_velocity=xdot)


@dataclass(frozen=True)
class RotorLoads:
    platform: np.ndarray
    hub: np.ndarray
    hub_wind: float
    rotor_average_wind: float
    hub_velocity: float


@dataclass
class FloatingTurbine:
    """A turbine on a floating platform, its wind, its sea and its controller.

    Parameters
    ----------
    turbine : the rotor, drivetrain and limits (its hub height is above the platform's
        reference point, the still-water level).
    platform : the packed platform model (sea state, time step and duration included);
        its mass is the whole system's, RNA and tower included.
    disk : the rotor discretised into sectors.
    wind : the wind field; it must cover the rotor at rest.
    controller : a :class:`PaperController` or ROSCO (compiled loop) or any object with
        ``reset``/``step`` (a user's controller; stepped from Python).
    wind_signal : ``"rotor_average"`` (RAwind) or ``"hub"`` (HHwind) for the controller.
    thrust_ramp : the rotor loads on the platform are ramped in over this time [s] with
        (1 - cos)/2, from the equilibrium without them (the paper's Fig. 13 uses 100 s);
        0 starts from the equilibrium under the steady rotor loads.
    moordyn_dt : MoorDyn's internal step when the platform model uses MoorDyn lines.
    parallel_region : with a threaded disk and a compiled controller, ``"loop"`` (one
        parallel region for each chunk of steps, :func:`floating_loop_team`) or ``"step"``
        (one a step, :func:`stations_beside_held_loads`, as before 2026-12-25): the same
        numbers.
    """

    turbine: Turbine
    platform: PlatformModel
    disk: RotorDisk
    wind: WindField
    controller: object
    wind_signal: str = "rotor_average"
    thrust_ramp: float = 0.0
    moordyn_dt: float = 0.001
    parallel_region: str = "loop"

    def __post_init__(self) -> None:
        check_wind_signal(self.wind_signal)
        if self.parallel_region not in PARALLEL_REGIONS:
            raise ModelError(f"parallel_region must be one of {PARALLEL_REGIONS}, got {self.parallel_region!r}")
        self.controller = as_controller(self.controller)
        if self.thrust_ramp < 0:
            raise ModelError(f"thrust ramp must be >= 0 s, got {self.thrust_ramp}")
        if compiled_controller(self.controller) and abs(self.controller.dt - self.platform.dt) > 1e-12:
            raise ModelError(f"controller time step {self.controller.dt} s differs from the simulation step "
                             f"{self.platform.dt} s")
        self.rotor = RotorOnPlatform(self.turbine, self.disk, self.wind)
        self.apex_body = self.rotor.apex_body
        self.ramp = wave_ramp_factor(np.arange(self.platform.n_steps + 1) * self.platform.dt, self.thrust_ramp)
        self.last_share_out = None  # set by run() on a threaded disk: (first thread's, others') stations, last step
        self.last_helper_steps = 0  # set by run() with a team: the steps its helpers solved stations in, summed

    # -- set-up ------------------------------------------------------------------------
    def rotor_loads_at(self, q: np.ndarray, rotor_speed: float, pitch: float, torque: float) -> np.ndarray:
        """The rotor's loads on the platform (6,) at rest at pose q at t = 0, with the
        generator reaction ``torque`` (steady: the aerodynamic torque)."""
        return self.rotor.loads_at(q, None, rotor_speed, pitch, torque).platform

    def steady_pose(self, rotor_speed: float, pitch: float, torque: float, iterations: int = 3) -> np.ndarray:
        """The static equilibrium under the rotor's steady loads (fixed-point iteration:
        the loads depend on the pose through the rotor's tilt and height)."""
        q = static_equilibrium(self.platform)
        for _ in range(iterations):
            q = static_equilibrium(self.platform, self.rotor_loads_at(q, rotor_speed, pitch, torque))
        return q

    def initial_pose(self, rotor_speed: float, pitch: float, torque: float) -> np.ndarray:
        """Where a run starts: the equilibrium under the steady rotor loads, or without them
        when the thrust is ramped in."""
        if self.thrust_ramp > 0:
            return static_equilibrium(self.platform)
        return self.steady_pose(rotor_speed, pitch, torque)

    # -- running -----------------------------------------------------------------------
    def prepare(self, rotor_speed: float, pitch: float, torque: float, q0: np.ndarray | None = None,
                v0: np.ndarray | None = None, external_force: np.ndarray | None = None,
                meta: dict | None = None) -> tuple[_Run, dict]:
        """The arrays of a run from rotor speed [rad/s], pitch [rad] and generator torque
        [N m], the platform at rest at ``q0`` (default: :meth:`initial_pose`), and its
        metadata; the controller is reset."""
        model = self.platform
        n = model.n_steps
        if q0 is None:
            q0 = self.initial_pose(rotor_speed, pitch, torque)
        external = np.zeros((n + 1, 6)) if external_force is None else \
            np.ascontiguousarray(np.broadcast_to(external_force, (n + 1, 6)), float).copy()
        y = np.zeros(N_STATE)
        y[:6] = q0
        if v0 is not None:
            y[6:12] = v0
        y[OMEGA] = rotor_speed
        n_lines = len(model.platform.mooring.lines) if model.mooring_model == "moordyn" else model.lines.n_lines
        rec = Records(np.full((n + 1, N_STATE), np.nan), np.full((n + 1, N_ROTOR_RECORD), np.nan),
                      np.full((n + 1, n_lines), np.nan), np.full((n + 1, 6), np.nan))
        run = _Run(platform_state(y, model), Forcing(external, self.ramp), model.packed(), self.rotor.arrays(),
                   self.rotor.drivetrain(), step_work(N_STATE, model.lines.n_lines, model.strips.n_strips), rec)
        gear = self.turbine.drivetrain.gearbox_ratio
        self.controller.reset(Measurements(0.0, rotor_speed, rotor_speed * gear, pitch, torque))
        meta = dict(meta or {})
        meta.update(turbine=self.turbine.name, strategy=self.controller.name, wind_signal=self.wind_signal,
                    thrust_ramp=self.thrust_ramp, n_radial=self.disk.n_radial, n_azimuth=self.disk.n_azimuth,
                    inflow=self.disk.inflow.model, blade_geometry=self.disk.geometry,
                    unsteady_aero=self.disk.airfoil.model, platform=model.platform.name, waves=model.waves.description, dt=model.dt,
                    drag_model=model.drag_model, mooring_model=model.mooring_model)
        return run, meta

    def run(self, rotor_speed: float, pitch: float, torque: float, q0: np.ndarray | None = None,
            v0: np.ndarray | None = None, external_force: np.ndarray | None = None, meta: dict | None = None,
            progress=None, chunk: int = 5000) -> xr.Dataset:
        """Simulate the platform model's duration from rotor speed [rad/s], pitch [rad] and
        generator torque [N m]; the platform starts at rest at ``q0`` (default: the static
        equilibrium under the steady rotor loads, or without them when the thrust is
        ramped in). Raises :class:`SimulationUnstable` with the results up to the failure
        in ``.partial``."""
        started = _time.perf_counter()
        model = self.platform
        run, meta = self.prepare(rotor_speed, pitch, torque, q0, v0, external_force, meta)
        rec = run.records
        self.last_share_out = None
        self.last_helper_steps = 0
        try:
            if model.mooring_model != "moordyn" and compiled_controller(self.controller):
                self._initial(run, pitch, torque)
                done = self._compiled_loop(run, progress, chunk)
            else:
                done = self._python_loop(run, pitch, torque, progress)
        except SimulationUnstable as exc:
            exc.partial = self._dataset(rec, exc.step, meta)
            raise
        if self.disk.threads > 1:  # stations of the first thread (hub up) and of the others (tip down)
            from_tip = int(run.rotor.work.claims[1])
            self.last_share_out = (self.disk.n_radial - from_tip, from_tip)
        meta["wall_time_s"] = round(_time.perf_counter() - started, 3)
        return self._dataset(rec, done, meta)

    def _initial(self, run: _Run, pitch, torque):
        f0 = np.zeros(N_STATE)
        ok, _, _, _ = floating_initial(run.state, float(pitch), float(torque), run.forcing, run.platform, run.rotor,
                                       run.drive, run.records, f0)
        if not ok:
            raise SimulationUnstable("mooring did not converge at the initial pose", 0.0, run.state.y.copy(), step=0)
        push_history(run.state.f_hist, f0)
        run.state.counters[0] = 1
        run.records.rotor[0, C_WIND_OP] = np.nan

    def _fail(self, status: int, step: int, y: np.ndarray):
        t = step * self.platform.dt
        what = LOOP_STATUS[status]
        if status == 4 and hasattr(self.controller, "failure_message"):
            what += f" ({self.controller.failure_message()})"
        raise SimulationUnstable(f"simulation unstable at t = {t:.3f} s: {what}; {describe_state(y[:6])}; "
                                 f"rotor speed {y[OMEGA] * 30 / np.pi:.4g} rpm", t, y.copy(), step=step)

    def _compiled_loop(self, run: _Run, progress, chunk) -> int:
        model = self.platform
        weight = 1.0 if self.wind_signal == "hub" else 0.0
        controller = self.controller.packed()
        team = station_team(self.disk.threads) if self.disk.threads > 1 and self.parallel_region == "loop" else None
        k = 0
        while k < model.n_steps:
            last = min(k + chunk, model.n_steps)
            if team is None:
                done, status = floating_loop(k, last, model.dt, run.state, run.forcing, run.platform, run.rotor,
                                             run.drive, run.work, run.records, controller, weight)
            else:
                done, status = self._team_chunk(run, k, last, controller, weight, team)
            k += done
            if status:
                self._fail(status, k, run.state.y)
            if progress is not None:
                progress(k, model.n_steps)
        return k

    def _team_chunk(self, run: _Run, first: int, last: int, controller, weight: float, team: StationTeam):
        """Steps first -> last on this thread (the lead) and ``team.threads - 1`` helpers on
        threads of their own, started for the chunk and stopped at its end."""
        reset_team(team)
        helpers = [threading.Thread(target=team_helper, args=(h, team, run.platform, run.state, run.rotor, run.work),
                                    name=f"fowtsim-stations-{h}", daemon=True) for h in range(1, team.threads)]
        try:
            for thread in helpers:
                thread.start()
            return floating_loop_team(first, last, self.platform.dt, run.state, run.forcing, run.platform,
                                      run.rotor, run.drive, run.work, run.records, controller, weight, team)
        finally:
            team.sync[::TEAM_SLOTS] = TEAM_STOP  # also when the lead did not run (the helpers stop on it)
            for thread in helpers:
                thread.join()
            self.last_helper_steps += int(team.sync[TEAM_SLOTS + 3::TEAM_SLOTS].sum())

    def _python_loop(self, run: _Run, pitch, torque, progress) -> int:
        """Each step from Python (a controller without arrays, MoorDyn lines): the same
        :class:`fowtsim.sim.stepper.FloatingStepper` the step API uses."""
        from fowtsim.sim.stepper import FloatingStepper

        stepper = FloatingStepper(self, run, pitch, torque)
        try:
            for n in range(self.platform.n_steps):
                stepper.step()
                if progress is not None and (n + 1) % 200 == 0:
                    progress(n + 1, self.platform.n_steps)
        finally:
            stepper.close()
        return self.platform.n_steps

    def _dataset(self, rec: Records, n_done: int, meta: dict) -> xr.Dataset:
        ds = platform_dataset(self.platform, rec.y[:, :12], rec.tension, n_done, meta)
        channels = rotor_channels(ROTOR_CHANNELS, self.disk.inflow.model == "dynamic")
        ds = ds.assign(channel_variables(channels, rec.rotor, n_done + 1))
        rows = n_done + 1
        accelerations = body_accelerations(rec.y[:rows], rec.acc[:rows])
        ds = ds.assign(channel_variables(PLATFORM_ACCELERATION_CHANNELS, accelerations))
        if self.turbine.structure is not None:
            ds = ds.assign(structural_channels(self.turbine, rec.y[:rows, :6], rec.y[:rows, 6:12], rec.acc[:rows],
                                               rec.rotor[:rows], self.ramp[:rows], self.rotor.shaft_body,
                                               self.rotor.apex_body))
        return ds


class _Run(NamedTuple):
    """The arrays of one run of :class:`FloatingTurbine`."""

    state: PlatformState
    forcing: Forcing
    platform: object  # fowtsim.sim.platform.PlatformArrays
    rotor: object     # fowtsim.sim.rotor.RotorArrays
    drive: Drivetrain
    work: StepWork
    records: Records


@njit
def imposed_motion_loop(n_steps, dt, q_series, v_series, omega0, rotor, drive, controller, hub_signal_weight,
                        rec_rotor, rec_force):
    """The rotor and the paper's controller on a platform whose motion is prescribed
    (q, v (n_steps + 1, 6) at every step): Eq. (9) by Adams-Bashforth 2, the BEMT once per
    step, as in the bottom-fixed loop. Records the rotor channels and the rotor's loads on
    the platform. Returns the number of steps recorded."""
    q_series, v_series, rotor, controller = borrowed(q_series), borrowed(v_series), borrowed(rotor), borrowed(controller)
    rec_rotor, rec_force = borrowed(rec_rotor), borrowed(rec_force)  # no reference counts
    inertia, gear, efficiency = drive
    cstate = controller.state
    hub = rotor.work.hub
    y = np.zeros(N_STATE)
    cmd = np.zeros(4)
    rotor_force = np.zeros(6)
    omega = omega0
    f_prev = 0.0
    for n in range(n_steps + 1):
        pitch = cstate[ck.S_PITCH]
        torque = cstate[ck.S_TORQUE]
        for i in range(6):
            y[i] = q_series[n, i]
            y[6 + i] = v_series[n, i]
        y[OMEGA] = omega
        hh, ra, xdot = floating_rotor(n * dt, y, pitch, torque, 1.0, n > 0, rotor, gear, rotor_force)
        record_rotor(n, omega, pitch, torque, efficiency, gear, rotor.work, hh, ra, xdot, inflow_tau1(rotor.inflow),
                     rec_rotor)
        for i in range(6):
            rec_force[n, i] = rotor_force[i]
        if not np.isfinite(hub[3]) or not (0.0 < omega < MAX_ROTOR_SPEED):
            return n
        signal = hub_signal_weight * hh + (1.0 - hub_signal_weight) * ra
        ck.controller_step(omega, signal, xdot, controller, cmd)
        rec_rotor[n, C_WIND_OP] = cmd[2]
        f = (hub[3] - gear * torque) / inertia
        if n == 0:
            omega += dt * f
        else:
            omega += dt * (1.5 * f - 0.5 * f_prev)
        f_prev = f
    return n_steps + 1


def harmonic_motion(dof: str, amplitude: float, frequency: float, n_steps: int, dt: float,
                    about_height: float = 0.0, ramp_cycles: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """Platform poses and rates (n_steps + 1, 6) of a sinusoidal motion A sin(2 pi f t) in
    one DOF (m, or rad for rotations), ramped in over ``ramp_cycles`` periods.

    A rotation turns the platform about the point ``about_height`` [m] on its centreline
    (the paper rotates about the system's CoM), so the reference point moves too.
    """
    if dof not in DOF_NAMES:
        raise ModelError(f"dof must be one of {DOF_NAMES}, got {dof!r}")
    if not (np.isfinite(frequency) and frequency > 0):
        raise ModelError(f"frequency must be positive and finite, got {frequency}")
    if not (np.isfinite(amplitude) and amplitude >= 0):
        raise ModelError(f"amplitude must be finite and not negative (a phase is not an amplitude), got {amplitude}")
    if not (np.isfinite(dt) and dt > 0):
        raise ModelError(f"dt must be positive and finite, got {dt}")
    if int(n_steps) != n_steps or n_steps < 1:
        raise ModelError(f"n_steps must be a whole number of steps, at least 1, got {n_steps}")
    if not (np.isfinite(ramp_cycles) and ramp_cycles >= 0) or not np.isfinite(about_height):
        raise ModelError(f"ramp_cycles must be finite and not negative and about_height finite, got {ramp_cycles} "
                         f"and {about_height}")
    k = DOF_NAMES.index(dof)
    t = np.arange(n_steps + 1) * dt
    w = 2 * np.pi * frequency
    t_ramp = ramp_cycles / frequency
    ramp = wave_ramp_factor(t, t_ramp)
    ramp_rate = np.zeros_like(t)
    if t_ramp > 0:
        inside = t < t_ramp
        ramp_rate[inside] = 0.5 * np.pi / t_ramp * np.sin(np.pi * t[inside] / t_ramp)
    a = amplitude * ramp * np.sin(w * t)
    a_dot = amplitude * (ramp * w * np.cos(w * t) + ramp_rate * np.sin(w * t))
    q = np.zeros((t.size, 6))
    v = np.zeros((t.size, 6))
    q[:, k] = a
    v[:, k] = a_dot
    if k in (3, 4) and about_height != 0.0:
        # the reference point on a circle about (0, 0, about_height): for pitch it moves
        # by -h sin(a) in x and h (1 - cos a) in z (roll: +h sin(a) in y)
        h = about_height
        lateral = -h * np.sin(a) if k == 4 else h * np.sin(a)
        j = 0 if k == 4 else 1
        q[:, j] = lateral
        v[:, j] = (-h if k == 4 else h) * np.cos(a) * a_dot
        q[:, 2] = h * (1 - np.cos(a))
        v[:, 2] = h * np.sin(a) * a_dot
    return q, v


def imposed_motion(turbine: Turbine, disk: RotorDisk, wind: WindField, controller: PaperController,
                   q: np.ndarray, v: np.ndarray, dt: float, rotor_speed: float, pitch: float, torque: float,
                   wind_signal: str = "rotor_average") -> xr.Dataset:
    """The rotor and the paper's controller on a platform moving as prescribed by poses
    ``q`` and rates ``v`` (n + 1, 6) at step dt (the paper's Fig. 14): rotor channels, the
    imposed motion and the rotor's loads on the platform reference point."""
    if not isinstance(controller, PaperController):
        raise ModelError("imposed motion runs the paper's controller family (compiled loop)")
    check_wind_signal(wind_signal)
    q = np.ascontiguousarray(q, float)
    v = np.ascontiguousarray(v, float)
    if q.shape != v.shape or q.ndim != 2 or q.shape[1] != 6:
        raise ModelError(f"q and v must both have shape (n + 1, 6), got {q.shape} and {v.shape}")
    if q.shape[0] < 2 or not (np.isfinite(q).all() and np.isfinite(v).all()):
        raise ModelError("q and v need at least two finite rows (the start and one step)")
    if not (np.isfinite(dt) and dt > 0):
        raise ModelError(f"dt must be positive and finite, got {dt}")
    n_steps = q.shape[0] - 1
    rotor = RotorOnPlatform(turbine, disk, wind)
    rec_rotor = np.full((n_steps + 1, N_ROTOR_RECORD), np.nan)
    rec_force = np.full((n_steps + 1, 6), np.nan)
    controller.reset(Measurements(0.0, rotor_speed, rotor_speed * turbine.drivetrain.gearbox_ratio, pitch, torque))
    done = imposed_motion_loop(n_steps, dt, q, v, float(rotor_speed), rotor.arrays(), rotor.drivetrain(),
                               controller.packed(), 1.0 if wind_signal == "hub" else 0.0, rec_rotor, rec_force)
    if done < n_steps + 1:
        raise SimulationError(f"rotor run away or non-finite loads at t = {done * dt:.2f} s under imposed motion")
    t = np.arange(n_steps + 1) * dt
    data = channel_variables(PLATFORM_CHANNELS, np.hstack([q, v]), prefix="imposed ")
    data.update(channel_variables(rotor_channels(ROTOR_CHANNELS, disk.inflow.model == "dynamic"), rec_rotor))
    data.update(channel_variables(ROTOR_LOAD_CHANNELS, rec_force))
    ds = xr.Dataset(data, coords={"time": ("time", t, {"units": "s"})})
    name = controller.name
    ds.attrs.update(turbine=turbine.name, strategy=name, wind_signal=wind_signal, dt=dt)
    return ds
