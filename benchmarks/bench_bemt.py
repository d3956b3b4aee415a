"""Sector solves per second of the BEMT on a full 50 x 36 disk, cold and warm-started,
on one core (issue: foundation). Prints a JSON line last.

The warm case mimics a time loop at dt = 0.05 s in 15 m/s turbulent, sheared wind: each
call sees the previous inflow plus a slow mean change and independent 0.05 m/s changes
per sector, with the rotor at rated speed and 11.7 deg pitch.

``warm_disk_ms`` times ``disk_loads`` called from Python, as a script uses it (each call
packs the disk's arrays and checks its arguments); ``warm_disk_kernel_us`` times the same
warm solves from a compiled loop, as the coupled simulation runs them (the fastest of five
runs of 1000 disks: noise on a shared host only adds time).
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
from fowtsim.aero.steady import steady_inflow  # noqa: E402
from fowtsim.aero.unsteady_airfoil import UnsteadyAirfoil  # noqa: E402
from fowtsim.io.turbines import load_turbine  # noqa: E402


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
        "cold_disk_ms": 1e3 * cold_s / n_cold,
        "warm_residual_evals_per_sector": warm_evals,
        "cold_residual_evals_per_sector": evals / (n_cold * n_sectors),
    }
    print(f"full disk, warm-started: {result['warm_disk_ms']:.3f} ms "
          f"({result['warm_sector_solves_per_s'] / 1e6:.2f} M sector solves/s, "
          f"{warm_evals:.2f} residual evaluations per sector)")
    print(f"the same from a compiled loop: {kernel_us:.0f} us ({1e3 * kernel_us / n_sectors:.0f} ns a sector)")
    print(f"full disk, cold:         {result['cold_disk_ms']:.3f} ms "
          f"({result['cold_sector_solves_per_s'] / 1e6:.2f} M sector solves/s)")
    print(json.dumps(result))
    return result


if __name__ == "__main__":
    main()
