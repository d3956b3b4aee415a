"""Thrust against hub velocity for imposed platform motion at 12 m/s (paper Fig. 14):
surge 1 m at 0.1 Hz and pitch 1 deg at 0.036 Hz about the system's CoM, with the three
control strategies of Table 3; prints the aerodynamic damping (the thrust in phase with
the hub velocity) and writes the loops to fig14_thrust_loops.png. With
``--dynamic-inflow`` the rotor's induction lags the loads (Øye's filter, AeroDyn's
DBEMT; docs/paper-comparison.md, "With dynamic inflow").

Run: .venv/bin/python examples/04_imposed_motion_damping.py [--dynamic-inflow]
"""

import sys

import numpy as np

from fowtsim.aero.dynamic_inflow import DynamicInflow

from fowtsim.cases.control_study import control_schedule
from fowtsim.control.strategies import PaperController, strategy
from fowtsim.io.turbines import load_turbine
from fowtsim.plots.floating import plot_thrust_loops
from fowtsim.post.damping import harmonic_damping
from fowtsim.sim.floating import harmonic_motion, imposed_motion
from fowtsim.wind.field import steady_field

turbine = load_turbine("IEA-15-240-RWT")
schedule, steady, disk = control_schedule(turbine)
if "--dynamic-inflow" in sys.argv:
    disk = disk.with_inflow(DynamicInflow("dynamic"))
dt, wind_speed, com_height = 0.05, 12.0, -1.67  # Table 1: CoM 1.67 m below the still-water level
wind = steady_field(wind_speed, turbine.rotor.hub_height)
start = steady.operating_point(wind_speed)
for dof, amplitude, frequency in (("surge", 1.0, 0.1), ("pitch", np.deg2rad(1.0), 0.036)):
    q, v = harmonic_motion(dof, amplitude, frequency, int(round(12 / frequency / dt)), dt, about_height=com_height)
    runs, labels = [], []
    for name in ("baseline", "const_kbeta", "modified"):
        controller = PaperController(turbine, schedule, strategy(name, max_pitch_rate=np.deg2rad(8.0)), dt)
        ds = imposed_motion(turbine, disk, wind, controller, q, v, dt, start.rotor_speed, start.pitch,
                            start.generator_torque)
        c, _ = harmonic_damping(ds.time.values, ds.RotFxi.values * 1e3, ds.HubTVxi.values, frequency,
                                start=4 / frequency)
        print(f"{dof:>5} {name:>12}: aerodynamic damping {c / 1e3:8.1f} kN s/m")
        runs.append(ds)
        labels.append(f"{name} ({c / 1e3:.0f} kN s/m)")
    print("wrote", plot_thrust_loops(runs, labels, f"fig14_thrust_loops_{dof}.png", start=8 / frequency,
                                     title=f"imposed {dof}, {wind_speed:g} m/s"))
