"""Wall time of the paper's DLC 1.6 sweep (issue 15): Table 4's seven sea states x the
three strategies of Table 3, one hour each (`examples/sweeps/dlc16_table4.yaml`), on a
local Dask cluster of two single-threaded workers, from the sweep file to every case's
NetCDF and the summary. The wind-field and schedule caches start empty (a temporary
``$FOWTSIM_CACHE_DIR``; the compiled kernels' cache is the user's, as a second run of
any sweep finds it), so each of the seven fields is generated once and read by the other
two strategies, and the steady schedule is made by the first worker to need it and read
from disk by a worker that starts after it is written. Prints a JSON line last with
``wall_s``, ``cases``, ``simulated_hours``, ``failed`` (the baseline stalls at some
speeds, as the paper's negative damping predicts: those runs stop early and count as
failed, not as simulated hours).

    .venv/bin/python benchmarks/bench_sweep.py [--workers N] [--warm-cache]
"""

from __future__ import annotations

import json
import os
import shutil
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent


def main(workers: int = 2, warm_cache: bool = False) -> dict:
    from fowtsim._numerics.jit import cache_root
    from fowtsim.cases.sweep import load_sweep, run_sweep

    scratch = Path(tempfile.mkdtemp(prefix="bench_sweep_"))
    if not warm_cache:
        # cold wind and schedule caches beside the user's numba cache (the kernels compile once per machine)
        numba_cache = cache_root() / "numba"
        os.environ["FOWTSIM_CACHE_DIR"] = str(scratch / "cache")
        (scratch / "cache").mkdir()
        if numba_cache.is_dir():
            os.symlink(numba_cache, scratch / "cache" / "numba")
    try:
        start = time.perf_counter()
        _, cases = load_sweep(HERE.parent / "examples" / "sweeps" / "dlc16_table4.yaml")
        result = run_sweep(cases, scratch / "out", workers=workers)
        wall = time.perf_counter() - start
        hours = sum(c.case.duration for c in cases if c.name in result.ran) / 3600.0
        figures = {"benchmark": "sweep", "wall_s": round(wall, 1), "cases": len(cases),
                   "simulated_hours": round(hours, 2), "failed": len(result.failed), "workers": workers,
                   "wind_cache": "warm" if warm_cache else "cold"}
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    return figures


if __name__ == "__main__":
    n = int(sys.argv[sys.argv.index("--workers") + 1]) if "--workers" in sys.argv else 2
    print(json.dumps(main(n, "--warm-cache" in sys.argv)))
