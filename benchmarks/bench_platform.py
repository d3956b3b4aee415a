"""Real-time factor of the platform alone (issue: platform): one hour of JONSWAP sea
(Hs 8.5 m, Tp 13.1 s, gamma 2.75, dt = Tp/200) with quasi-static mooring and Morison
drag on the VolturnUS-S, one core. Prints the set-up time, the time-loop time and a
JSON line last (``real_time_factor`` is for the time loop; compilation is cached).
"""

from __future__ import annotations

import json
import os
import resource
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

from fowtsim.io.platforms import load_platform  # noqa: E402
from fowtsim.sim.platform import PlatformIntegrator, PlatformModel  # noqa: E402
from fowtsim.sim.drivers import static_equilibrium  # noqa: E402
from fowtsim.waves import WaveRealisation  # noqa: E402


def main() -> dict:
    duration, tp = 3600.0, 13.1
    dt = tp / 200
    platform = load_platform("VolturnUS-S")
    t0 = time.perf_counter()
    waves = WaveRealisation.irregular_jonswap(8.5, tp, gamma=2.75, duration=duration + dt, dt=dt,
                                              seed=1, depth=platform.water_depth)
    model = PlatformModel.build(platform, waves, dt=dt, duration=duration, drag_model="members",
                                mooring_model="quasi-static")
    q0 = static_equilibrium(model)
    setup_s = time.perf_counter() - t0
    # warm the compiled loop (cache load / first call) on a throw-away integrator
    PlatformIntegrator(model, q0).advance(10)
    best = float("inf")
    for _ in range(3):
        it = PlatformIntegrator(model, q0)
        t1 = time.perf_counter()
        it.advance()
        best = min(best, time.perf_counter() - t1)
    result = {
        "benchmark": "platform",
        "real_time_factor": duration / best,
        "loop_s": best,
        "us_per_step": 1e6 * best / model.n_steps,
        "setup_s": setup_s,
        "steps": model.n_steps,
        "wave_components": waves.n_components,
        "drag_strips": model.strips.n_strips,
        "peak_memory_gb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2,
    }
    print(f"one hour, dt = {dt:.4f} s ({model.n_steps} steps, {waves.n_components} wave components, "
          f"{model.strips.n_strips} drag strips): loop {best:.2f} s "
          f"({result['us_per_step']:.1f} us/step), set-up {setup_s:.2f} s")
    print(json.dumps(result))
    return result


if __name__ == "__main__":
    main()
