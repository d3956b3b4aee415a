"""Cases the threading and compilation tests share: short, on a small disk and grid."""

from __future__ import annotations

DT = 13.1 / 200  # Tp / 200, the Table 6 sea state's step


def small_turbulent_case(turbine, duration: float, wave_ramp: float = 10.0):
    """The Table 6 conditions (12 m/s class B, JONSWAP Hs 8.5 m, Tp 13.1 s, seed 3) for
    ``duration`` seconds on a 12 x 8 disk and a 9 x 9 grid: (platform model, wind field,
    control settings, schedule, disk, the 12 m/s operating point)."""
    from fowtsim.cases.control_study import control_schedule
    from fowtsim.io.platforms import load_platform
    from fowtsim.sim.platform import PlatformModel
    from fowtsim.waves.realisation import WaveRealisation
    from fowtsim.wind.turbulence import TurbulenceSpec, generate_turbulence

    platform = load_platform("VolturnUS-S")
    cs, schedule, disk = control_schedule(turbine, n_radial=12, n_azimuth=8)
    field = generate_turbulence(TurbulenceSpec(mean_speed=12.0, duration=duration + DT, dt=DT, turbulence_class="B",
                                               seed=3, n_y=9, n_z=9))
    waves = WaveRealisation.irregular_jonswap(8.5, 13.1, gamma=2.75, duration=duration + DT, dt=DT, seed=3,
                                              depth=platform.water_depth)
    model = PlatformModel.build(platform, waves, dt=DT, duration=duration, wave_ramp=wave_ramp)
    return model, field, cs, schedule, disk, schedule.operating_point(12.0)
