"""Sector solves per second of the BEMT on a full 50 x 36 disk, cold and warm-started,
on one core (issue: foundation). Prints a JSON line last.

The warm case mimics a time loop at dt = 0.05 s in 15 m/s turbulent, sheared wind: each
call sees the previous inflow plus a slow mean change and independent 0.05 m/s changes
per sector, with the rotor at rated speed and 11.7 deg pitch.

``warm_disk_ms`` times ``disk_loads`` called from Python, as a script uses it (each call
packs the disk's arrays and checks its arguments); ``warm_disk_kernel_us`` times the same
warm solves from a compiled loop, as the coupled simulation runs them (the fastest of five
runs of 1000 disks: noise on a shared host only adds time).

``coupled_disk_kernel_us`` and ``coupled_residual_evals_per_sector``: the same compiled loop
along a sequence like the coupled hour's (issue 15): 600 steps of Tp / 200 = 0.0655 s of the
class B 12 m/s field of ``bench_floating.py`` (seed 1) sampled at the sectors of the rotor at
rest, the pitch and rotor speed those of the modified controller's schedule at the
disk-averaged wind filtered as the controller filters it (first order, 0.5 rad/s). Its
inflow changes as the loop's do (smoothly in time, sector by sector), where the first
sequence adds independent noise to every sector.
"""

from __future__ import annotations

import json
import os
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from fowtsim._numerics import njit  # noqa: E402
from fowtsim.aero.dynamic_inflow import DynamicInflow  # noqa: E402
from fowtsim.aero.rotor import BemtState, RotorDisk, disk_loads, disk_loads_kernel  # noqa: E402
from fowtsim.aero.steady import shaft_to_inertial, steady_inflow  # noqa: E402
from fowtsim.aero.unsteady_airfoil import UnsteadyAirfoil  # noqa: E402
from fowtsim.cases.control_study import control_schedule  # noqa: E402
from fowtsim.control import controller as kernel  # noqa: E402
from fowtsim.control.strategies import PaperController, strategy  # noqa: E402
from fowtsim.io.turbines import load_turbine  # noqa: E402
from fowtsim.wind.field import disk_points  # noqa: E402
from fowtsim.wind.turbulence import TurbulenceSpec, generate_turbulence  # noqa: E402


@njit
def _sequence_loop(winds, omegas, pitches, warm, disk, memory, inflow, airfoil, hub):
    evals = 0
    for k in range(winds.shape[0]):
        evals += disk_loads_kernel(0.0, winds[k], omegas[k], pitches[k], disk, memory, inflow, airfoil,
                                   warm or k > 0, hub)
    return evals


@njit
def _warm_loop(n, winds, omega, pitch, disk, memory, inflow, airfoil, hub):
    evals = 0
    for k in range(n):
        evals += disk_loads_kernel(0.0, winds[k % winds.shape[0]], omega, pitch, disk, memory, inflow, airfoil,
                                   True, hub)
    return evals


def kernel_disk_us(disk, winds, omega, pitch, state, runs=5, n=1000) -> float:
    """Fastest time per warm disk solve of ``runs`` compiled loops of ``n`` disks [us]."""
    args = (np.ascontiguousarray(winds), float(omega), float(pitch), disk.arrays(), state.memory(),
            DynamicInflow().state(disk.axis_distance, 0), UnsteadyAirfoil().state(disk.polars, disk.chord, 0),
            np.zeros(6))
    _warm_loop(2, *args)
    best = np.inf
    for _ in range(runs):
        t0 = time.perf_counter()
        _warm_loop(n, *args)
        best = min(best, (time.perf_counter() - t0) / n)
    return 1e6 * best


def coupled_like_sequence(turbine, disk, n_steps: int = 600):
    """(winds (n, N_r, N_theta, 3) in the shaft frame, rotor speeds, pitches) of the
    coupled-like sequence (module docstring)."""
    dt = 13.1 / 200
    rotor = turbine.rotor
    field = generate_turbulence(TurbulenceSpec(mean_speed=12.0, duration=n_steps * dt + 1.0, dt=dt,
                                               turbulence_class="B", seed=1))
    rot = shaft_to_inertial(rotor.shaft_tilt)
    inertial = disk.sector_positions() @ rot.T
    points = inertial.reshape(-1, 3) + np.array([0.0, 0.0, rotor.hub_height])
    average, area_weights = disk_points(rotor.hub_height, rotor.hub_radius, rotor.tip_radius)
    cs, _, _ = control_schedule(turbine)
    packed = PaperController(turbine, cs, strategy("modified"), dt).packed()
    winds = np.empty((n_steps,) + inertial.shape)
    omegas, pitches = np.empty(n_steps), np.empty(n_steps)
    filtered = None
    gain = 1.0 - np.exp(-0.5 * dt)
    for k in range(n_steps):
        winds[k] = field.sample(k * dt, points).reshape(inertial.shape) @ rot
        ra = float(area_weights @ field.sample(k * dt, average)[:, 0])
        filtered = ra if filtered is None else filtered + gain * (ra - filtered)
        omegas[k] = np.interp(filtered, packed.grid, packed.table[kernel.R_OMEGA])
        pitches[k] = np.interp(filtered, packed.grid, packed.table[kernel.R_PITCH])
    return winds, omegas, pitches


def coupled_disk_us(turbine, disk, runs=5) -> tuple[float, float]:
    """Fastest time per warm disk solve along the coupled-like sequence [us] and the
    residual evaluations per sector of its warm solves (each run starts cold at its first
    step, untimed, then times the warm rest)."""
    winds, omegas, pitches = coupled_like_sequence(turbine, disk)
    state = BemtState.empty(disk)
    args = (disk.arrays(), state.memory(), DynamicInflow().state(disk.axis_distance, 0),
            UnsteadyAirfoil().state(disk.polars, disk.chord, 0), np.zeros(6))
    best, evals = np.inf, 0
    for _ in range(runs):
        _sequence_loop(winds[:1], omegas[:1], pitches[:1], False, *args)
        t0 = time.perf_counter()
        evals = _sequence_loop(winds[1:], omegas[1:], pitches[1:], True, *args)
        best = min(best, (time.perf_counter() - t0) / (winds.shape[0] - 1))
    return 1e6 * best, evals / ((winds.shape[0] - 1) * disk.n_radial * disk.n_azimuth)


def main() -> dict:
    turbine = load_turbine("IEA-15-240-RWT")
    disk = RotorDisk.from_rotor(turbine.rotor, 50, 36)
    n_sectors = disk.n_radial * disk.n_azimuth
    omega, pitch = turbine.limits.rated_rotor_speed, np.deg2rad(11.7)
    base = steady_inflow(disk, 15.0, 0.14)
    rng = np.random.default_rng(1)
    winds = [base * (1 + 0.002 * np.sin(0.05 * k)) + 0.05 * rng.standard_normal(base.shape)
             for k in range(64)]
    state = BemtState.empty(disk)
    disk_loads(disk, base, omega, pitch, state)  # compile / load the cache

    n_warm = 3000
    evals = 0
    t0 = time.perf_counter()
    for k in range(n_warm):
        disk_loads(disk, winds[k % 64], omega, pitch, state)
        evals += state.n_evals
    warm_s = time.perf_counter() - t0
    warm_evals = evals / (n_warm * n_sectors)

    kernel_us = kernel_disk_us(disk, np.array(winds), omega, pitch, state)

    coupled_us, coupled_evals = coupled_disk_us(turbine, disk)

    n_cold = 300
    evals = 0
    t0 = time.perf_counter()
    for k in range(n_cold):
        state.warm = False
        disk_loads(disk, winds[k % 64], omega, pitch, state)
        evals += state.n_evals
    cold_s = time.perf_counter() - t0

    result = {
        "benchmark": "bemt",
        "disk": f"{disk.n_radial}x{disk.n_azimuth}",
        "warm_sector_solves_per_s": n_warm * n_sectors / warm_s,
        "cold_sector_solves_per_s": n_cold * n_sectors / cold_s,
        "warm_disk_ms": 1e3 * warm_s / n_warm,
        "warm_disk_kernel_us": kernel_us,
        "warm_sector_ns_kernel": 1e3 * kernel_us / n_sectors,
        "coupled_disk_kernel_us": coupled_us,
        "coupled_residual_evals_per_sector": coupled_evals,
        "cold_disk_ms": 1e3 * cold_s / n_cold,
        "warm_residual_evals_per_sector": warm_evals,
        "cold_residual_evals_per_sector": evals / (n_cold * n_sectors),
    }
    print(f"full disk, warm-started: {result['warm_disk_ms']:.3f} ms "
          f"({result['warm_sector_solves_per_s'] / 1e6:.2f} M sector solves/s, "
          f"{warm_evals:.2f} residual evaluations per sector)")
    print(f"the same from a compiled loop: {kernel_us:.0f} us ({1e3 * kernel_us / n_sectors:.0f} ns a sector)")
    print(f"along a coupled-like sequence: {coupled_us:.0f} us ({coupled_evals:.2f} residual evaluations per sector)")
    print(f"full disk, cold:         {result['cold_disk_ms']:.3f} ms "
          f"({result['cold_sector_solves_per_s'] / 1e6:.2f} M sector solves/s)")
    print(json.dumps(result))
    return result


if __name__ == "__main__":
    main()
