"""Real-time factor of the coupled floating turbine at the paper's resolution (DESIGN.md
section 5: a one-hour coupled case in well under a minute on one core): the IEA 15 MW on
VolturnUS-S, Table 4 case 3 (DLC 1.6: IEC class B turbulence at 12 m/s, JONSWAP Hs 8.5 m,
Tp 13.1 s), one hour at dt = Tp / 200 = 0.0655 s, 50 x 36 sectors, Morison drag on the
members, quasi-static lines, the modified controller on RAwind. Prints a JSON line last
with ``real_time_factor`` and ``loop_s`` (the compiled time loop), ``setup_s`` (schedule,
wind field, waves and hydrodynamics packing) and ``peak_memory_gb`` (the process's peak: with
an empty kernel cache it includes the compilation, whose cycles wait for the collector until
it ends; 1.00-1.34 GB against 0.80 GB with the kernels cached on 2026-12-25, and ``setup_s``
then includes the schedule's kernels' compilation: run it twice after an edit); with
``--dynamic-inflow`` the same hour also runs with the rotor's dynamic inflow (issue 12)
and the line adds ``real_time_factor_dynamic_inflow`` and ``dynamic_inflow_cost`` (the
loop's time with it over the time without, minus 1); with ``--unsteady-aero`` likewise
with the unsteady airfoil model (``real_time_factor_unsteady_aero``, ``unsteady_aero_cost``);
``--pairs N`` times each such cost on N pairs of loops (the quasi-steady one, then the
model's, one after the other) and gives their median, ``*_cost_pairs``, and
``*_cost_best``: the fastest of the model's loops over the fastest quasi-steady one, minus 1
(noise on this shared host only ever adds time, so the fastest run of each is the least
disturbed; ``timeit``'s reasoning).
``end_to_end_s``: the same hour as a
user runs it, ``fowtsim run examples/floating/dlc16_12mps_modified.yaml`` as a new process
timed from its start to its exit (the interpreter, the imports, the case file, the written
NetCDF, statistics and figure), as a first run on the machine: the disk caches of
``$FOWTSIM_CACHE_DIR`` empty, so the windIO files are parsed and checked against windIO's
schema, the turbulence generated and the steady schedule made (the compiled kernels are
loaded from their cache as usual); ``end_to_end_cached_s`` the same run again, with the
parsed windIO files, the field and the schedule from the disk caches (a later run, or the
other cases of a sweep that share them). Before 2026-12-22 both were timed inside this
process after its own hour, which had already imported fowtsim, loaded the kernels and
parsed the windIO files (3.5 s less for a first run, 1.1 s for a later one, on the host of
2026-12-22). With ``--threads N`` (issue 15) the disk's
stations are solved on N threads: the hour also runs on one thread in the same process
and the line adds ``threads``, ``loop_s_one_thread`` and ``thread_speedup`` (the
one-thread loop's time over the N-thread one); the end-to-end runs use N threads. With
``--threads N --pairs K`` the two loops alternate K times (N threads, one thread, N, ...) and
the line adds ``thread_speedup_pairs`` (each pair's ratio), ``thread_speedup_median`` and
``thread_speedup_best`` (the fastest one-thread loop over the fastest N-thread one): on this
shared host each vCPU's speed moves by up to 2x within minutes, on its own
(docs/developer.md, 2026-12-25, "Two threads: where the step goes"), so a single pair's
ratio says more about the host than about the code. ``--parallel-region step`` runs the
threaded loops with one parallel region a step (``FloatingTurbine.parallel_region``, the
threaded loop before 2026-12-25) instead of one a chunk of steps (``loop``, the default);
the line then says ``parallel_region``.
"""

from __future__ import annotations

import json
import os
import resource
import sys
import time

THREADS = int(sys.argv[sys.argv.index("--threads") + 1]) if "--threads" in sys.argv else 1
PAIRS = int(sys.argv[sys.argv.index("--pairs") + 1]) if "--pairs" in sys.argv else 1
REGION = sys.argv[sys.argv.index("--parallel-region") + 1] if "--parallel-region" in sys.argv else "loop"
os.environ.setdefault("NUMBA_NUM_THREADS", str(THREADS))

import numpy as np  # noqa: E402

from fowtsim._numerics import set_threads  # noqa: E402
from fowtsim.aero.dynamic_inflow import DynamicInflow  # noqa: E402
from fowtsim.aero.unsteady_airfoil import UnsteadyAirfoil  # noqa: E402
from fowtsim.cases.control_study import control_schedule  # noqa: E402
from fowtsim.control.strategies import PaperController, strategy  # noqa: E402
from fowtsim.io.platforms import load_platform  # noqa: E402
from fowtsim.io.turbines import load_turbine  # noqa: E402
from fowtsim.sim.floating import FloatingTurbine  # noqa: E402
from fowtsim.sim.platform import PlatformModel  # noqa: E402
from fowtsim.waves.realisation import WaveRealisation  # noqa: E402
from fowtsim.wind.turbulence import TurbulenceSpec, generate_turbulence  # noqa: E402


def main() -> dict:
    duration, tp = 3600.0, 13.1
    dt = tp / 200
    turbine = load_turbine("IEA-15-240-RWT")
    platform = load_platform("VolturnUS-S")
    t0 = time.perf_counter()
    cs, schedule, disk = control_schedule(turbine)
    field = generate_turbulence(TurbulenceSpec(mean_speed=12.0, duration=duration + dt, dt=dt,
                                               turbulence_class="B", seed=1))
    waves = WaveRealisation.irregular_jonswap(8.5, tp, gamma=2.75, duration=duration + dt, dt=dt, seed=1,
                                              depth=platform.water_depth)
    model = PlatformModel.build(platform, waves, dt=dt, duration=duration, wave_ramp=60.0)
    setup_s = time.perf_counter() - t0
    op = schedule.operating_point(12.0)

    def simulate(model, rotor_disk=disk):
        controller = PaperController(turbine, cs, strategy("modified"), dt)
        sim = FloatingTurbine(turbine, model, rotor_disk, field, controller, "rotor_average", thrust_ramp=60.0,
                              parallel_region=REGION)
        q0 = sim.steady_pose(op.rotor_speed, op.pitch, op.generator_torque, iterations=0)
        t1 = time.perf_counter()
        ds = sim.run(op.rotor_speed, op.pitch, op.generator_torque, q0=q0)
        return time.perf_counter() - t1, ds

    set_threads(THREADS)
    threaded = disk.with_threads(THREADS)
    short = PlatformModel.build(platform, waves, dt=dt, duration=10 * dt)
    simulate(short, threaded)  # compile or load the cache
    if THREADS > 1:
        simulate(short, disk.with_threads(1))  # the one-thread loop too, or its compilation is timed
    loop_s, ds = simulate(model, threaded)
    steps = model.n_steps
    peak_gb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024**2
    result = {"benchmark": "floating", "real_time_factor": duration / loop_s, "loop_s": loop_s,
              "us_per_step": 1e6 * loop_s / steps, "setup_s": setup_s, "peak_memory_gb": peak_gb,
              "steps": steps, "sectors": disk.n_radial * disk.n_azimuth, "wave_components": int(waves.omega.size),
              "drag_strips": int(model.strips.n_strips),
              "pitch_std_deg": float(ds.PtfmPitch.sel(time=slice(300, None)).std())}
    if THREADS > 1:
        # pairs of loops, one thread then N, one after the other: each vCPU of this shared host
        # slows by up to 2x for minutes on its own, so one pair's ratio carries the drift
        one_loops, threaded_loops = [], [loop_s]
        for pair in range(PAIRS):
            one_loops.append(simulate(model, disk.with_threads(1))[0])
            if pair + 1 < PAIRS:
                threaded_loops.append(simulate(model, threaded)[0])
        ratios = [one / many for one, many in zip(one_loops, threaded_loops)]
        result.update(threads=THREADS, parallel_region=REGION, loop_s_one_thread=one_loops[0],
                      thread_speedup=ratios[0])
        if PAIRS > 1:
            result.update(thread_speedup_pairs=ratios, thread_speedup_median=float(np.median(ratios)),
                          thread_speedup_best=min(one_loops) / min(threaded_loops),
                          loop_s_one_thread_runs=one_loops, loop_s_threaded_runs=threaded_loops)
    # the rotor's unsteady models, each on the same hour when asked for: the loop's cost over the
    # quasi-steady one, the median over PAIRS pairs of loops run one after the other (the host's
    # speed drifts by more than the cost between runs minutes apart)
    variants = {"dynamic_inflow": ("--dynamic-inflow", threaded.with_inflow(DynamicInflow("dynamic"))),
                "unsteady_aero": ("--unsteady-aero", threaded.with_airfoil(UnsteadyAirfoil("hgm")))}
    for key, (flag, variant) in variants.items():
        if flag not in sys.argv:
            continue
        simulate(short, variant)
        costs, base_loops, model_loops = [], [], []
        for pair in range(PAIRS):
            base_s = loop_s if pair == 0 else simulate(model, threaded)[0]
            loop_v, ds_v = simulate(model, variant)
            costs.append(loop_v / base_s - 1.0)
            base_loops.append(base_s)
            model_loops.append(loop_v)
        # the host only ever adds time to a deterministic loop: the fastest of each kind is
        # the least disturbed estimate of its own cost
        result.update({f"real_time_factor_{key}": duration / loop_v, f"loop_s_{key}": loop_v,
                       f"{key}_cost": float(np.median(costs)), f"{key}_cost_pairs": costs,
                       f"{key}_cost_best": min(model_loops) / min(base_loops) - 1.0,
                       f"loop_s_{key}_runs": model_loops, "loop_s_quasi_steady_runs": base_loops,
                       f"pitch_std_deg_{key}": float(ds_v.PtfmPitch.sel(time=slice(300, None)).std())})
    result.update(end_to_end())
    print(f"1 h coupled, dt {dt:.4f} s ({steps} steps), {disk.n_radial} x {disk.n_azimuth} disk, "
          f"{result['wave_components']} wave components, {result['drag_strips']} strips: loop {loop_s:.1f} s "
          f"({result['us_per_step']:.0f} us/step, {result['real_time_factor']:.0f}x real time), "
          f"set-up {setup_s:.1f} s, peak memory {peak_gb:.2f} GB")
    print(json.dumps(result))
    return result


def end_to_end() -> dict:
    """``fowtsim run`` of the case as a new process, first with empty disk caches, then again."""
    import subprocess
    import tempfile
    from pathlib import Path

    import numba

    case = Path(__file__).resolve().parents[1] / "examples" / "floating" / "dlc16_12mps_modified.yaml"
    out: dict = {}
    with tempfile.TemporaryDirectory() as scratch:
        # empty disk caches (windIO parses, wind fields, schedules); the kernels' own cache kept
        env = dict(os.environ, FOWTSIM_CACHE_DIR=scratch, NUMBA_CACHE_DIR=numba.config.CACHE_DIR,
                   NUMBA_NUM_THREADS=str(THREADS))
        command = [sys.executable, "-c", "from fowtsim.cli import entry; entry()", "run", str(case),
                   "--threads", str(THREADS)]
        for key in ("end_to_end_s", "end_to_end_cached_s"):
            t0 = time.perf_counter()
            subprocess.run(command + ["--out", str(Path(scratch) / key)], env=env, check=True,
                           stdout=subprocess.DEVNULL)
            out[key] = time.perf_counter() - t0
    return out


if __name__ == "__main__":
    main()
