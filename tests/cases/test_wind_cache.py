"""The wind-field cache (issue 15; behaviour): a field generated once is read back bit for
bit, any setting that decides the field (seed, grid, duration, generator version) is a
different field, a half-written entry is generated again, workers that generate the same
field at once leave one whole entry, and the folder is kept under its size limit."""

from __future__ import annotations

import multiprocessing as mp
import time

import numpy as np
import pytest

from fowtsim.cases import wind_cache as cache
from fowtsim.wind.turbulence import TurbulenceSpec, generate_turbulence

SPEC = TurbulenceSpec(mean_speed=12.0, duration=60.0, dt=0.25, seed=3, n_y=5, n_z=5)


@pytest.fixture(autouse=True)
def cache_dir(tmp_path, monkeypatch):
    monkeypatch.setenv("FOWTSIM_CACHE_DIR", str(tmp_path))
    monkeypatch.delenv("FOWTSIM_WIND_CACHE", raising=False)
    return tmp_path / "wind"


def test_a_cached_field_is_the_generated_one_bit_for_bit(cache_dir):
    first = cache.cached_turbulence(SPEC)
    assert len(list(cache_dir.glob("*.npy"))) == 1
    start = time.perf_counter()
    again = cache.cached_turbulence(SPEC)
    hit = time.perf_counter() - start
    fresh = generate_turbulence(SPEC)
    for field in (first, again):
        assert field.u.dtype == fresh.u.dtype and np.array_equal(field.u, fresh.u)
        assert np.array_equal(field.y, fresh.y) and np.array_equal(field.z, fresh.z)
        assert (field.dt, field.propagation_speed, field.periodic) == (fresh.dt, fresh.propagation_speed, True)
    assert again.u.flags.writeable and again.u.flags.c_contiguous  # as the compiled loops take it
    assert hit < 1.0


@pytest.mark.parametrize("change", [{"seed": 4}, {"n_y": 7}, {"duration": 64.0}, {"turbulence_intensity": 0.1},
                                    {"shear_exponent": 0.2}, {"scaling": "none"}])
def test_any_setting_that_decides_the_field_is_another_field(change):
    other = TurbulenceSpec(**{**SPEC.__dict__, **change})
    assert cache.field_key(other) != cache.field_key(SPEC)
    assert cache.field_key(SPEC, np.float64) != cache.field_key(SPEC)


def test_a_new_generator_version_is_another_field(monkeypatch):
    key = cache.field_key(SPEC)
    monkeypatch.setattr(cache, "GENERATOR_VERSION", cache.GENERATOR_VERSION + 1)
    assert cache.field_key(SPEC) != key


def test_a_half_written_entry_is_generated_again(cache_dir):
    cache.cached_turbulence(SPEC)
    key = cache.field_key(SPEC)
    data = cache_dir / f"{key}.npy"
    data.write_bytes(data.read_bytes()[: data.stat().st_size // 2])
    again = cache.cached_turbulence(SPEC)
    assert np.array_equal(again.u, generate_turbulence(SPEC).u)
    assert data.stat().st_size > 1000 and cache._load(cache_dir, key) is not None


def test_the_cache_can_be_turned_off(cache_dir, monkeypatch):
    monkeypatch.setenv("FOWTSIM_WIND_CACHE", "off")
    cache.cached_turbulence(SPEC)
    assert not cache_dir.exists()


def _generate(_):
    return cache.cached_turbulence(SPEC).u.sum(dtype=np.float64)


def test_workers_generating_the_same_field_at_once_leave_one_whole_entry(cache_dir):
    with mp.get_context("spawn").Pool(2) as pool:
        sums = pool.map(_generate, range(4))
    assert len(set(sums)) == 1
    assert sorted(p.suffix for p in cache_dir.iterdir()) == [".json", ".npy"]  # no temporary left
    assert cache._load(cache_dir, cache.field_key(SPEC)) is not None


def test_the_least_recently_read_fields_go_when_the_folder_is_full(cache_dir, monkeypatch):
    size = generate_turbulence(SPEC).u.nbytes
    monkeypatch.setenv("FOWTSIM_WIND_CACHE_GB", str(2.5 * size / 1e9))
    specs = [TurbulenceSpec(**{**SPEC.__dict__, "seed": s}) for s in (1, 2, 3)]
    for s in specs[:2]:
        cache.cached_turbulence(s)
        time.sleep(0.05)
    cache.cached_turbulence(specs[0])  # read again: now the most recent
    time.sleep(0.05)
    cache.cached_turbulence(specs[2])  # over the limit: the seed-2 field goes
    kept = {p.stem for p in cache_dir.glob("*.json")}
    assert kept == {cache.field_key(specs[0]), cache.field_key(specs[2])}
