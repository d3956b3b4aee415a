"""Real-time factor of the bottom-fixed turbine (issue: rotor control): 10 minutes of the
15 m/s, TI 10 % turbulent case at dt = 0.05 s with the full 50 x 36 disk, the baseline
controller on RAwind, one core. Prints a JSON line last with ``real_time_factor`` (the
compiled time loop; the field generation and compilation are set-up).
"""

from __future__ import annotations

import json
import os
import time

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

from fowtsim.cases.control_study import control_schedule  # noqa: E402
from fowtsim.control.strategies import PaperController, strategy  # noqa: E402
from fowtsim.io.turbines import load_turbine  # noqa: E402
from fowtsim.sim.fixed import FixedTurbine  # noqa: E402
from fowtsim.wind.turbulence import TurbulenceSpec, generate_turbulence  # noqa: E402


def main() -> dict:
    duration, dt = 600.0, 0.05
    turbine = load_turbine("IEA-15-240-RWT")
    t0 = time.perf_counter()
    cs, schedule, disk = control_schedule(turbine)
    field = generate_turbulence(TurbulenceSpec(mean_speed=15.0, duration=duration, dt=dt,
                                               turbulence_intensity=0.10, seed=1))
    setup_s = time.perf_counter() - t0
    op = schedule.operating_point(15.0)
    FixedTurbine(turbine, disk, field, PaperController(turbine, cs, strategy("baseline"), dt), dt,
                 "rotor_average").run(1.0, op.rotor_speed, op.pitch, op.generator_torque)  # compile/load
    best = float("inf")
    for _ in range(2):
        sim = FixedTurbine(turbine, disk, field, PaperController(turbine, cs, strategy("baseline"), dt), dt,
                           "rotor_average")
        t1 = time.perf_counter()
        sim.run(duration, op.rotor_speed, op.pitch, op.generator_torque)
        best = min(best, time.perf_counter() - t1)
    steps = int(round(duration / dt)) + 1
    result = {"benchmark": "fixed", "real_time_factor": duration / best, "loop_s": best,
              "us_per_step": 1e6 * best / steps, "setup_s": setup_s, "steps": steps,
              "sectors": disk.n_radial * disk.n_azimuth}
    print(f"10 min at dt {dt} s, {disk.n_radial} x {disk.n_azimuth} disk: {best:.2f} s "
          f"({result['us_per_step']:.0f} us/step, {result['real_time_factor']:.0f}x real time)")
    print(json.dumps(result))
    return result


if __name__ == "__main__":
    main()
