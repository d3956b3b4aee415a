"""IEC Kaimal turbulence: hub mean and intensity, the Kaimal u-spectrum, the IEC
coherence at two separations, RAwind below HHwind, bad input. Kind: analytical
(statistical, fixed seeds) and bad input."""

from __future__ import annotations

import numpy as np
import pytest

from fowtsim.post.spectra import coherence, power_spectrum
from fowtsim.wind.field import WindFieldError, rotor_average_series
from fowtsim.wind.turbulence import (TurbulenceSpec, generate_turbulence, iec_coherence, kaimal_spectrum,
                                     ntm_sigma, target_spectra)

V = 15.0


def _spec(**kw):
    base = dict(mean_speed=V, duration=600.0, dt=0.1, turbulence_intensity=0.10, n_y=11, n_z=11)
    base.update(kw)
    return TurbulenceSpec(**base)


def _hub(field):
    return field.u[:, field.z.size // 2, field.y.size // 2, :]


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_hub_mean_and_intensity(seed):
    hub = _hub(generate_turbulence(_spec(seed=seed)))
    assert hub[:, 0].mean() == pytest.approx(V, rel=0.05)
    assert hub[:, 0].std() / V == pytest.approx(0.10, rel=0.05)
    # IEC: sigma_v = 0.8 sigma_u, sigma_w = 0.5 sigma_u
    assert hub[:, 1].std() == pytest.approx(0.8 * 1.5, rel=0.05)
    assert hub[:, 2].std() == pytest.approx(0.5 * 1.5, rel=0.05)


def test_unscaled_realisations_scatter_around_the_target():
    ti = [_hub(generate_turbulence(_spec(seed=s, scaling="none")))[:, 0].std() / V for s in range(1, 7)]
    assert np.mean(ti) == pytest.approx(0.10, rel=0.05)


def test_ntm_class_b():
    assert ntm_sigma(15.0, "B") == pytest.approx(0.14 * (0.75 * 15 + 5.6))
    assert _spec(turbulence_intensity=None, turbulence_class="B").sigma_u == pytest.approx(2.359)


def test_u_spectrum_follows_kaimal():
    spec = _spec(seed=4, duration=1200.0)
    field = generate_turbulence(spec)
    f_t, targets = target_spectra(spec)
    psd = []
    for iz in range(0, 11, 2):
        for iy in range(0, 11, 2):
            f, s = power_spectrum(field.u[:, iz, iy, 0], spec.dt, 120.0)
            psd.append(s)
    s = np.mean(psd, axis=0)
    target = np.interp(f, f_t, targets[0])
    for lo, hi in ((0.02, 0.05), (0.05, 0.2), (0.2, 1.0), (1.0, 4.0)):
        band = (f >= lo) & (f < hi)
        assert s[band].mean() / target[band].mean() == pytest.approx(1.0, abs=0.2), (lo, hi)
    # the unscaled IEC Kaimal has the -5/3 slope the target keeps
    assert np.log(kaimal_spectrum(4.0, 1, 340.2, V) / kaimal_spectrum(2.0, 1, 340.2, V)) / np.log(2) \
        == pytest.approx(-5 / 3, abs=0.01)


@pytest.mark.parametrize("steps", [1, 3])
def test_u_coherence_follows_iec(steps):
    spec = _spec(seed=5, duration=1200.0)
    field = generate_turbulence(spec)
    sep = steps * (field.y[1] - field.y[0])
    left = [field.u[:, iz, iy, 0] for iz in range(11) for iy in range(11 - steps)]
    right = [field.u[:, iz, iy + steps, 0] for iz in range(11) for iy in range(11 - steps)]
    f, c = coherence(np.array(left), np.array(right), spec.dt, 100.0)
    target = iec_coherence(f, sep, V, spec.coherence_scale)
    for f0 in (0.02, 0.05, 0.1):
        k = int(np.argmin(np.abs(f - f0)))
        assert c[k] == pytest.approx(target[k], abs=0.05), (sep, f0)


def test_rotor_average_fluctuates_less_than_the_hub_point():
    spec = TurbulenceSpec(mean_speed=V, duration=300.0, dt=0.1, turbulence_intensity=0.10, seed=2)
    field = generate_turbulence(spec)
    hh, ra = rotor_average_series(field, 150.0, 3.97, 120.97)
    assert ra.std() < 0.7 * hh.std()
    assert ra.mean() == pytest.approx(V * 0.99, rel=0.02)  # shear 0.14 lowers the disk mean slightly


@pytest.mark.parametrize("kw, message", [
    (dict(mean_speed=-3.0), "mean wind speed"),
    (dict(turbulence_intensity=1.5), "turbulence intensity"),
    (dict(turbulence_intensity=None, turbulence_class="D"), "turbulence class"),
    (dict(duration=0.0), "duration"),
    (dict(hub_height=100.0, height=260.0), "below the ground"),
    (dict(scaling="exact"), "scaling"),
    (dict(period="prime"), "period must be one of smooth, exact, got 'prime'"),
])
def test_bad_turbulence_input(kw, message):
    with pytest.raises(WindFieldError, match=message):
        _spec(**kw)


def test_grid_that_misses_the_rotor_is_rejected():
    field = generate_turbulence(_spec(width=100.0, height=100.0, duration=20.0))
    with pytest.raises(WindFieldError, match="does not cover the rotor"):
        rotor_average_series(field, 150.0, 3.97, 120.97)


def test_wind_command_writes_field_series_and_figures(tmp_path):
    import xarray as xr
    from click.testing import CliRunner

    from fowtsim.cli import main
    from fowtsim.io.turbsim import read_bts

    out = tmp_path / "wind"
    result = CliRunner().invoke(main, ["wind", "--mean", "12", "--class", "A", "--duration", "60",
                                       "--dt", "0.1", "--points", "11", "--out", str(out)])
    assert result.exit_code == 0, result.output
    bts = read_bts(out / "wind.bts")
    ds = xr.open_dataset(out / "wind.nc")
    assert bts.u.shape == (600, 11, 11, 3) and ds.u.shape == (600, 11, 11)
    np.testing.assert_allclose(bts.u[..., 0], ds.u.values, atol=0.01)  # int16 quantisation
    series = np.loadtxt(out / "wind_series.csv", delimiter=",", skiprows=1)
    assert series.shape == (600, 3) and series[:, 2].std() < series[:, 1].std()
    for name in ("fig10a_wind_series.png", "spectra.png", "coherence.png"):
        assert (out / name).stat().st_size > 10_000
    bad = CliRunner().invoke(main, ["wind", "--mean", "-5", "--out", str(tmp_path / "bad")])
    # refused at the option, with its bounds (positive, at most the IEC class I reference speed)
    assert bad.exit_code == 2 and "'--mean': -5.0 is not in the range 0.0<x<=50.0" in bad.output
    bad = CliRunner().invoke(main, ["wind", "--mean", "10", "--ti", "1.2", "--out", str(tmp_path / "bad")])
    assert bad.exit_code == 2 and "turbulence intensity" in bad.output


@pytest.mark.parametrize("period, steps", [("smooth", 640), ("exact", 604)])
def test_wind_command_period_option(tmp_path, period, steps):
    """``fowtsim wind --period``: 60.3 s at 0.1 s is 603 steps, made 640 (2 x 320, 5-smooth
    half) or 604."""
    from click.testing import CliRunner

    from fowtsim.cli import main
    from fowtsim.io.turbsim import read_bts

    out = tmp_path / period
    result = CliRunner().invoke(main, ["wind", "--mean", "12", "--duration", "60.3", "--dt", "0.1", "--points", "5",
                                       "--period", period, "--no-plots", "--out", str(out)])
    assert result.exit_code == 0, result.output
    assert read_bts(out / "wind.bts").u.shape == (steps, 5, 5, 3)


def test_threads_make_the_same_field_bit_for_bit():
    """The rows of points on two threads: the same numbers (the same draws, phasors and
    FFT per point); a hub between grid rows (its scale needs two rows before any is
    stored)."""
    spec = _spec(n_y=6, n_z=7, duration=300.0)
    one = generate_turbulence(spec)
    assert np.array_equal(one.u, generate_turbulence(spec, threads=2).u)
    assert np.array_equal(one.u, generate_turbulence(spec, threads=5).u)
    with pytest.raises(WindFieldError, match="threads must be a positive whole number, got 0"):
        generate_turbulence(spec, threads=0)


def _five_smooth(n: int) -> bool:
    for p in (2, 3, 5):
        while n % p == 0:
            n //= p
    return n == 1


def test_the_smooth_period_is_the_next_even_length_whose_half_is_five_smooth():
    """TurbSim's rule (the NWTC library's PSF, primes up to 5 here), checked by counting up
    from duration / dt; "exact" is generator version 1's duration / dt made even."""
    for duration, dt in ((300.0, 0.1), (300.7, 0.1), (61.3, 0.1), (1200.0655, 0.0655), (3600.0655, 0.0655),
                         (3600.05, 0.05)):
        nt = int(round(duration / dt))
        expected = next(n for n in range(nt + nt % 2, 4 * nt, 2) if _five_smooth(n // 2))
        assert _spec(duration=duration, dt=dt).n_steps == expected
        assert _spec(duration=duration, dt=dt, period="exact").n_steps == nt + nt % 2
    # the paper's hour at dt = Tp / 200 = 0.0655 s: 54 964 = 4 x 7 x 13 x 151 steps made 55 296 = 2^11 x 27
    assert (_spec(duration=3600.0655, dt=0.0655).n_steps, _spec(duration=3600.0655, dt=0.0655,
                                                                 period="exact").n_steps) == (55296, 54964)


def test_an_exact_period_makes_generator_version_1s_field():
    """``period="exact"`` keeps the fields made before the smooth period: the hub-adjacent
    point of a 300.7 s field (3008 steps) at three times, as generator version 1 made them
    (fowtsim 20d3a5f, to float32 rounding; the smooth field of 3072 steps is another
    realization)."""
    field = generate_turbulence(_spec(n_y=4, n_z=4, duration=300.7, seed=5, period="exact"))
    assert field.u.shape == (3008, 4, 4, 3)
    version_1 = [[16.901363372802734, 0.8245177865028381, 1.754285216331482],
                 [13.140889167785645, 2.335031032562256, -1.0062146186828613],
                 [16.600215911865234, 0.10237918049097061, 0.31795692443847656]]
    np.testing.assert_allclose(field.u[[0, 1000, 3007], 2, 1, :], version_1, rtol=1e-6)
    smooth = generate_turbulence(_spec(n_y=4, n_z=4, duration=300.7, seed=5))
    assert smooth.u.shape == (3072, 4, 4, 3)
    assert not np.allclose(smooth.u[[0, 1000, 3007], 2, 1, :], version_1, rtol=1e-3)


@pytest.mark.parametrize("duration", [300.0, 300.7])
def test_hub_between_grid_points_has_exactly_the_target_intensity(duration):
    """TurbSim's ScaleIEC = 1: the bilinear hub series between four grid points carries
    the target sigma exactly (to the float32 of the stored field), over the whole period,
    also when the period is rounded up (300.7 s at 0.1 s: 3072 steps)."""
    spec = _spec(n_y=4, n_z=4, duration=duration, seed=5)
    field = generate_turbulence(spec)
    assert not np.any(np.isclose(field.y, 0.0)) and not np.any(np.isclose(field.z, spec.hub_height))
    z0 = int(np.searchsorted(field.z, spec.hub_height)) - 1
    y0 = int(np.searchsorted(field.y, 0.0)) - 1
    wz = (spec.hub_height - field.z[z0]) / (field.z[z0 + 1] - field.z[z0])
    wy = (0.0 - field.y[y0]) / (field.y[y0 + 1] - field.y[y0])
    u = field.u.astype(float)
    hub = ((1 - wz) * ((1 - wy) * u[:, z0, y0] + wy * u[:, z0, y0 + 1])
           + wz * ((1 - wy) * u[:, z0 + 1, y0] + wy * u[:, z0 + 1, y0 + 1]))
    _, spectra = target_spectra(spec)
    df = 1.0 / (spec.n_steps * spec.dt)
    for k in range(3):
        assert hub[:, k].std() == pytest.approx(np.sqrt(spectra[k].sum() * df), rel=1e-5)
