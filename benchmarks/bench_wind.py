"""Wind benchmark (issue: wind inflow): generate one hour of a 21 x 21 three-component IEC
field at dt = 0.05 s (the paper's grid, 15 m/s, class B), then interpolate it at the
50 x 36 rotor-disk points at every step. Prints seconds, peak memory and a JSON line
last with ``generation_s``, ``peak_memory_gb`` and ``interp_us_per_step`` (the compiled
kernel with its work arrays, as the coupled time loop calls it; the Python wrapper's
figure is given too).
"""

from __future__ import annotations

import json
import os
import resource
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

import numpy as np  # noqa: E402

from fowtsim.wind.field import _inv_step, disk_points, sample_field  # noqa: E402
from fowtsim.wind.turbulence import TurbulenceSpec, generate_turbulence  # noqa: E402


def main() -> dict:
    spec = TurbulenceSpec(mean_speed=15.0, duration=3600.0, dt=0.05, seed=1, turbulence_class="B")
    t0 = time.perf_counter()
    field = generate_turbulence(spec)
    generation_s = time.perf_counter() - t0
    peak_gb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2

    pts, _ = disk_points(spec.hub_height, 3.97, 120.97, 50, 36)
    # a coned, tilted rotor 5 m upwind of the tower: the sectors see different time planes
    pts[:, 0] = -5.0 - 0.1 * (pts[:, 2] - spec.hub_height)
    out = np.empty((pts.shape[0], 3))
    offsets = np.empty((pts.shape[0], 2), np.int64)
    weights = np.empty((pts.shape[0], 3))
    args = (field.u, field.y[0], _inv_step(field.y), field.z[0], _inv_step(field.z), 1.0 / field.dt,
            field.propagation_speed, field.periodic)
    sample_field(*args, 0.0, pts, out, offsets, weights)
    n = field.n_steps
    best = np.inf
    for _ in range(3):
        t1 = time.perf_counter()
        for k in range(n):
            sample_field(*args, k * spec.dt, pts, out, offsets, weights)
        best = min(best, (time.perf_counter() - t1) / n)
    t2 = time.perf_counter()
    for k in range(20000):
        field.sample(k * spec.dt, pts, out)
    wrapper = (time.perf_counter() - t2) / 20000
    result = {
        "benchmark": "wind",
        "generation_s": generation_s,
        "peak_memory_gb": peak_gb,
        "interp_us_per_step": 1e6 * best,
        "interp_wrapper_us_per_step": 1e6 * wrapper,
        "steps": n,
        "grid": [spec.n_z, spec.n_y],
        "disk_points": int(pts.shape[0]),
    }
    print(f"generation of 1 h, 21 x 21 x 3, dt 0.05 s: {generation_s:.1f} s, peak memory {peak_gb:.2f} GB")
    print(f"disk interpolation, {pts.shape[0]} points: {1e6 * best:.1f} us/step compiled, "
          f"{1e6 * wrapper:.1f} us/step through WindField.sample")
    print(json.dumps(result))
    return result


if __name__ == "__main__":
    main()
