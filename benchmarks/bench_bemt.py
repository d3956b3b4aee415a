"""Sector solves per second of the BEMT on a full 50 x 36 disk, cold and warm-started,
on one core (issue: foundation). Prints a JSON line last.

The warm case mimics a time loop at dt = 0.05 s in 15 m/s turbulent, sheared wind: each
call sees the previous inflow plus a slow mean change and independent 0.05 m/s changes
per sector, with the rotor at rated speed and 11.7 deg pitch.
"""

from __future__ import annotations

import json
import os
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from fowtsim.aero.rotor import BemtState, RotorDisk, disk_loads  # noqa: E402
from fowtsim.aero.steady import steady_inflow  # noqa: E402
from fowtsim.io.turbines import load_turbine  # noqa: E402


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
        "cold_disk_ms": 1e3 * cold_s / n_cold,
        "warm_residual_evals_per_sector": warm_evals,
        "cold_residual_evals_per_sector": evals / (n_cold * n_sectors),
    }
    print(f"full disk, warm-started: {result['warm_disk_ms']:.3f} ms "
          f"({result['warm_sector_solves_per_s'] / 1e6:.2f} M sector solves/s, "
          f"{warm_evals:.2f} residual evaluations per sector)")
    print(f"full disk, cold:         {result['cold_disk_ms']:.3f} ms "
          f"({result['cold_sector_solves_per_s'] / 1e6:.2f} M sector solves/s)")
    print(json.dumps(result))
    return result


if __name__ == "__main__":
    main()
