"""Real-time factor of the floating turbine with the real ROSCO in the loop (issue:
coupling core): the Table 5 case with ROSCO, `examples/floating/rosco_regular_12mps.yaml`
(700 s, steady 12 m/s, regular waves H 5 m T 10 s, 50 x 36 sectors, dt 0.05 s), one core.
ROSCO's DISCON is called from the compiled loop; the same case stepped from Python (the
path of a controller without arrays) is timed too. Prints a JSON line last with
``real_time_factor`` (the time loop) and ``python_stepped_real_time_factor``.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

os.environ.setdefault("NUMBA_NUM_THREADS", "1")

from fowtsim.cases.floating_runs import build_floating  # noqa: E402
from fowtsim.cases.schema import load_case  # noqa: E402
from fowtsim.sim.control import PythonStepped  # noqa: E402

CASE = Path(__file__).resolve().parents[1] / "examples" / "floating" / "rosco_regular_12mps.yaml"


def _timed(case, python_stepped: bool) -> tuple[float, float]:
    sim, op = build_floating(case, CASE)
    rosco = sim.controller
    if python_stepped:
        sim.controller = PythonStepped(rosco)
    q0 = sim.initial_pose(op.rotor_speed, op.pitch, op.generator_torque)
    t0 = time.perf_counter()
    ds = sim.run(op.rotor_speed, op.pitch, op.generator_torque, q0=q0)
    loop_s = time.perf_counter() - t0
    rosco.close()
    return loop_s, float(ds.PtfmPitch.sel(time=slice(400, None)).std())


def main() -> dict:
    case = load_case(CASE)
    t0 = time.perf_counter()
    _timed(case, False)  # compile / load the cache
    first_s = time.perf_counter() - t0
    compiled = min(_timed(case, False) for _ in range(2))
    stepped = _timed(case, True)
    return {
        "benchmark": "rosco",
        "real_time_factor": case.duration / compiled[0],
        "loop_s": compiled[0],
        "python_stepped_real_time_factor": case.duration / stepped[0],
        "python_stepped_loop_s": stepped[0],
        "first_run_s": first_s,
        "steps": int(round(case.duration / case.time_step)),
        "pitch_std_deg": compiled[1],
        "pitch_std_deg_python_stepped": stepped[1],
    }


if __name__ == "__main__":
    print(json.dumps(main()))
