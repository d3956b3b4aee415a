"""The rotor's unsteady aerodynamics after a blade-pitch step (beyond the paper, issue 12):
the IEA 15 MW in steady 11 m/s at a constant 7.2 rpm, the collective pitch stepped from 0
to 2 deg, the thrust of the four rotor models: quasi-steady (the paper), dynamic inflow
(Øye, AeroDyn's DBEMT: the wake's lag, tens of seconds), unsteady airfoil aerodynamics
(Hansen-Gaunaa-Madsen, AeroDyn's UA_Mod 4: the sections' lag, a fraction of a second)
and both. Prints the thrust just after the step and 1 s and 30 s after it against the new
steady value, and writes pitch_step_thrust.png (docs/theory.md).

Run: .venv/bin/python examples/05_unsteady_rotor_pitch_step.py
"""

import math

import numpy as np

from fowtsim.aero.dynamic_inflow import DynamicInflow
from fowtsim.aero.rotor import RotorDisk
from fowtsim.aero.steady import shaft_to_inertial
from fowtsim.aero.unsteady_airfoil import UnsteadyAirfoil
from fowtsim.io.turbines import load_turbine
from fowtsim.plots._mpl import pyplot, save_figure
from fowtsim.sim.rotor import rotor_aero_step, rotor_arrays
from fowtsim.wind.field import steady_field

DT, STEP_AT, DURATION = 0.025, 5.0, 60.0
WIND, OMEGA = 11.0, 7.2 * 2 * math.pi / 60

turbine = load_turbine("IEA-15-240-RWT")
rotor = turbine.rotor
wind = steady_field(WIND, rotor.hub_height, 0.0, duration=1.0, dt=1.0)
apex = np.array([rotor.apex_offset[0], 0.0, rotor.hub_height])
models = {"quasi-steady": (DynamicInflow(), UnsteadyAirfoil()),
          "dynamic inflow": (DynamicInflow("dynamic"), UnsteadyAirfoil()),
          "unsteady airfoil": (DynamicInflow(), UnsteadyAirfoil("hgm")),
          "both": (DynamicInflow("dynamic"), UnsteadyAirfoil("hgm"))}
t = np.arange(int(DURATION / DT) + 1) * DT
pitch = np.where(t < STEP_AT, 0.0, math.radians(2.0))
thrust = {}
for name, (inflow, airfoil) in models.items():
    disk = RotorDisk.from_rotor(rotor, 50, 36, inflow=inflow).with_airfoil(airfoil)
    arrays = rotor_arrays(disk, wind, shaft_to_inertial(rotor.shaft_tilt), apex)
    series = np.empty(t.size)
    for n, (tn, p) in enumerate(zip(t, pitch)):
        rotor_aero_step(tn, OMEGA, p, n > 0, arrays)
        series[n] = arrays.work.hub[0]
    thrust[name] = series

k = int(round(STEP_AT / DT))
new_steady = thrust["quasi-steady"][-1]
print(f"thrust before the step {thrust['quasi-steady'][k - 1] / 1e3:.0f} kN, new steady value {new_steady / 1e3:.0f} kN")
for name, series in thrust.items():
    after = [series[k], series[k + int(1.0 / DT)], series[k + int(30.0 / DT)]]
    print(f"{name:>16}: at the step {after[0] / 1e3:7.0f} kN, 1 s after {after[1] / 1e3:7.0f} kN, "
          f"30 s after {after[2] / 1e3:7.0f} kN")

plt = pyplot()
fig, ax = plt.subplots(figsize=(8, 4.5))
for name, series in thrust.items():
    ax.plot(t - STEP_AT, series / 1e3, label=name)
ax.axhline(new_steady / 1e3, color="k", lw=0.6, ls=":")
ax.set(xlabel="time after the pitch step [s]", ylabel="rotor thrust [kN]", xlim=(-2, DURATION - STEP_AT),
       title=f"IEA 15 MW, {WIND:g} m/s, 7.2 rpm: pitch 0 -> 2 deg")
ax.legend()
print("wrote", save_figure(fig, "pitch_step_thrust.png"))
