"""Refactor guard: a few example cases, cut to 150 s, give the channels recorded before the
coupling core was restructured (issue 11), to 1e-9 of each channel's range. Kind:
regression (a physics change that moves these must regenerate the files on purpose:
``python tests/sim/test_reference_runs.py --write TAG`` writes ``reference_runs_TAG.npz``,
and the commit says why).

One recording per host kind: the iterative BEMT converges to a tolerance, so a last-bit
difference in the host's numerics decides some iteration counts and grows to ~1e-7 of
range in 150 s of the coupled loop; measured 2026-12-18 on an AMD EPYC host without
AVX-512 against the recording of 2026-12-16, the code and the package versions unchanged
(bb451ff; the platform-only case still matched). Where the last bit comes from was not
located (a candidate: numpy picks its exp, arccos, ... kernels by the CPU's SIMD level).
So a run must match one recording wholly, every channel to 1e-9; each file records the
host it was made on (``_host``).

Re-recorded 2026-12-18 on the AMD EPYC host for the wave excitation's vectorised sine and
cosine (fowtsim._numerics.trig, within one unit in the last place of the C library's): the
coupled cases moved by at most 7.8e-12 of range, the platform case's surge, heave, pitch and
line tensions by 4e-15 of range, its roll, sway and their rates (about 1e-6 in size, the
mooring's asymmetry) by 2e-15 absolute, 1.8e-9 of their range. The recording of the
2026-12-16 host went with it: it recorded the earlier sine and cosine, and that host is not
here to record the new ones.

Re-recorded 2026-12-20 on an AMD EPYC host (family 23 model 1; the 2026-12-18 recording
still matched it wholly) for the Prandtl factor tabulated against |sin phi| / c
(fowtsim.aero.bemt, within 3e-9 of the exact factor where the earlier table was within
9e-9): the factor moved by up to 9.7e-9 and the hub loads by up to 1e-9 of the largest
component; the channels moved by at most 9.0e-8 of range (blade-root moments of the fixed
case; medians 3.1e-9, 1.7e-9 and 9.3e-9 for the three coupled cases); the platform case,
which has no rotor, is unchanged.

Recorded 2026-12-21 on an AMD EPYC host with AVX-512 (family 25 model 17; numpy finds
AVX512F and AVX512_SKX, numba compiles for znver4), the code unchanged (8942db4), because
no recording matched it: against the AVX2 recording the fixed case moved by up to 6.3e-7
of range (RootMyc3), the two coupled cases by 1.8e-7 and 4.6e-7, the platform case by
8.5e-10, the BEMT's iteration counts again deciding where last bits grow.

Re-recorded 2026-12-22 on the AMD EPYC host without AVX-512 (family 25 model 1; the
2026-12-20 recording still matched it wholly) for two changes of the warm BEMT solve
(fowtsim.aero.bemt): an iterate is also accepted when the secant's next step, its estimate of
the distance to the root, is below 1e-9 rad (3.14 residual evaluations a sector against 3.34,
the same closeness to Brent's roots), and the warm start's rotation to the predicted angle is
a series up to 0.06 rad in place of atan2 (within one unit in the last place). The
channels moved by at most 7.3e-7 of range in the fixed case (RootMxc2; median 2.4e-8),
2.0e-6 and 5.3e-7 in the two coupled cases (RootMxc1, PtfmRVxi; medians 9.4e-8, 6.6e-8),
as last-bit differences grow over 150 s of the coupled loop; the platform case is
unchanged. With them the steady schedule's generator torque above rated became the rated
torque wherever the aerodynamic torque of the solved pitch exceeded it by its root's
tolerance (fowtsim.aero.operating_points): a further 2.3e-9 of range (fig13 case) and
5.2e-10 (fixed case). The AVX-512 recording of 2026-12-21 went with it: it recorded the earlier
iteration, and no host with AVX-512 was here to record the new one.

Re-recorded 2026-12-22 (fourth session, the same AVX2 host) for the warm BEMT's handling of
an iterate whose step is below the tolerance but whose residual is above ``_ACCEPT_RESIDUAL``
(fowtsim.aero.bemt): it takes one more secant step where it was solved cold by Brent's
method (4.3 sectors a step of the coupled-like sequence, nearly all at the innermost
station; the same closeness to Brent's roots, hub loads within 1.8e-9). The channels
moved by at most 5.2e-7 of range in the fixed case (RootMyc3; median 1.6e-8), 3.8e-7 and
1.5e-7 in the two coupled cases (TwrBsMzt, RootMxc3; medians 5.7e-8, 1.3e-8); the
platform case is unchanged. Recorded again the same day for two sums made in another order
(the disk's loads as each station's sum, made beside its solve, then the stations' in turn,
fowtsim.aero.rotor.station_loads; the disk average of Eq. 33 in four interleaved partial
sums, fowtsim.sim.rotor.disk_average; both within round-off of the single running sums):
against the recording before it, at most 4.5e-7 of range (fixed case, RootMyc3; median
1.4e-8), 3.3e-7 and 1.3e-7 (TwrBsMzt, RootMxc3); the platform case unchanged.

Recorded 2026-12-25 on an AMD EPYC host with AVX-512 (family 26 model 2; numpy finds AVX512F
and AVX512_SKX, numba compiles for znver5), the code unchanged (e3e3959), because no recording
matched it: against the AVX2 recording the fixed case moved by up to 2.5e-7 of range
(RootMyc3; median 7.8e-9), the two coupled cases by 7.2e-8 and 1.8e-7 (RootMxc3, TwrBsMzt;
medians 6.2e-9, 2.7e-8), the platform case not at all. The AVX2 recording stays for the
host without AVX-512.

The turbulent case runs with ``wind.period: exact`` since 2026-12-21 (the turbulence
generator's version 2 rounds the period up to a fast FFT length by default, another
realization): this guards the coupling, not the generator, and the exact period keeps
the field both recordings were made with, where the AVX2 host that made one is not here to
record a new field. The smooth period is tested in ``tests/wind/test_turbulence.py``."""

from __future__ import annotations

import json
import platform
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

ROOT = Path(__file__).resolve().parents[2]
DATA_DIR = ROOT / "tests" / "data"
RECORDINGS = sorted(DATA_DIR.glob("reference_runs*.npz"))
CASES = ("examples/fixed_table2/fixed_12mps_RA.yaml", "examples/floating/table5_regular_12mps_modified.yaml",
         "examples/floating/fig13_still_12mps_baseline.yaml", "examples/platform_regular_waves.yaml")
EVERY = 20  # keep every 20th sample
TOLERANCE = 1e-9  # of each channel's range
HOST_KEY = "_host"


def _run(case_file: str):
    from fowtsim.cases.runner import simulate
    from fowtsim.cases.schema import parse_case

    path = ROOT / case_file
    data = yaml.safe_load(path.read_text())
    data["duration"] = "150 s"
    data.setdefault("output", {})["plots"] = False
    if data.get("wind", {}).get("kind") == "turbulent":
        data["wind"]["period"] = "exact"  # the field the recordings were made with (module docstring)
    return simulate(parse_case(data, path), None, path).dataset


def _key(case_file: str, channel: str) -> str:
    return f"{Path(case_file).stem}/{channel}"


def host() -> dict:
    """What decides the last bits of the setup's numerics: the CPU and numpy's SIMD level."""
    model = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                  if line.startswith("model name")), platform.processor()) if Path("/proc/cpuinfo").exists() \
        else platform.processor()
    from numpy._core._multiarray_umath import __cpu_features__ as features

    return {"cpu": model, "machine": platform.machine(), "numpy": np.__version__,
            "numpy_simd_found": [k for k in ("AVX512F", "AVX512_SKX", "AVX2", "FMA3") if features.get(k)]}


def mismatch(ref, case_file: str, ds) -> str | None:
    """The first channel of ``case_file`` that ``ds`` does not reproduce from recording
    ``ref``, with its deviation, or None when every channel matches."""
    names = [k.split("/", 1)[1] for k in ref.files if k.startswith(Path(case_file).stem + "/")]
    if not names or set(names) != set(ds.data_vars):
        return f"channels differ: {sorted(set(names) ^ set(ds.data_vars))}"
    for name in names:
        want = ref[_key(case_file, name)]
        got = ds[name].values[::EVERY]
        scale = max(float(np.nanmax(np.abs(want))), 1e-30)
        if not np.array_equal(np.isnan(got), np.isnan(want)):
            return f"{name}: NaN where the recording has none, or the other way"
        deviation = float(np.nanmax(np.abs(got - want))) / scale
        if not deviation <= TOLERANCE:
            return f"{name}: {deviation:.3g} of range"
    return None


def _recorded_host(ref) -> str:
    return str(ref[HOST_KEY]) if HOST_KEY in ref.files else "not recorded (2026-12-16, before hosts were noted)"


def test_there_is_a_recording():
    assert RECORDINGS, f"no reference_runs*.npz in {DATA_DIR}"


@pytest.mark.parametrize("case_file", CASES)
def test_channels_match_the_recorded_reference(case_file):
    ds = _run(case_file)
    report = []
    for path in RECORDINGS:
        ref = np.load(path)
        problem = mismatch(ref, case_file, ds)
        if problem is None:
            return
        report.append(f"{path.name} (host {_recorded_host(ref)}): {problem}")
    pytest.fail(f"{case_file} matches no recording on this host ({json.dumps(host())}):\n" + "\n".join(report))


def test_a_changed_run_is_caught():
    """The comparison itself: a channel moved by 1e-8 of its range is a mismatch."""
    import xarray as xr

    ref = np.load(RECORDINGS[0])
    case = CASES[-1]
    names = [k.split("/", 1)[1] for k in ref.files if k.startswith(Path(case).stem + "/")]
    data = {n: ("time", np.repeat(ref[_key(case, n)], EVERY)) for n in names}
    ds = xr.Dataset(data)
    assert mismatch(ref, case, ds) is None
    name = next(n for n in names if np.isfinite(ds[n].values).all())
    moved = ds[name].values.copy()
    moved[EVERY * (ref[_key(case, name)].size - 1)] += 1e-8 * max(float(np.nanmax(np.abs(moved))), 1e-30)
    assert mismatch(ref, case, ds.assign({name: ("time", moved)})).startswith(name)


if __name__ == "__main__" and "--write" in sys.argv:
    tag = sys.argv[sys.argv.index("--write") + 1]
    arrays = {HOST_KEY: np.array(json.dumps(host()))}
    for case_file in CASES:
        ds = _run(case_file)
        arrays.update({_key(case_file, k): ds[k].values[::EVERY] for k in ds.data_vars})
    target = DATA_DIR / f"reference_runs_{tag}.npz"
    DATA_DIR.mkdir(exist_ok=True)
    np.savez_compressed(target, **arrays)
    print("wrote", target)
