"""The bottom-fixed IEA 15 MW in 15 m/s turbulent wind (TI 10 %), baseline control on the
hub-height wind against the rotor-disk-averaged wind (paper Figs. 10-11).

Run: .venv/bin/python examples/02_fixed_turbine_hh_vs_ra.py
"""

from fowtsim.cases.control_study import control_schedule
from fowtsim.control.strategies import PaperController, strategy
from fowtsim.io.turbines import load_turbine
from fowtsim.sim.fixed import FixedTurbine
from fowtsim.wind.turbulence import TurbulenceSpec, generate_turbulence

turbine = load_turbine("IEA-15-240-RWT")
schedule, steady, disk = control_schedule(turbine)
dt, duration = 0.05, 600.0
wind = generate_turbulence(TurbulenceSpec(mean_speed=15.0, duration=duration, dt=dt,
                                          turbulence_intensity=0.10, seed=1))
start = steady.operating_point(15.0)
for signal in ("hub", "rotor_average"):
    controller = PaperController(turbine, schedule, strategy("baseline"), dt)
    ds = FixedTurbine(turbine, disk, wind, controller, dt, signal).run(
        duration, start.rotor_speed, start.pitch, start.generator_torque).sel(time=slice(60, None))
    print(f"{signal:>13}: rotor speed {float(ds.RotSpeed.mean()):.3f} +- {float(ds.RotSpeed.std()):.3f} rpm, "
          f"thrust std {float(ds.RtFldFxh.std()):.0f} kN, pitch std {float(ds.BldPitch1.std()):.2f} deg")
