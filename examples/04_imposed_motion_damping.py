"""Thrust against hub velocity for imposed platform motion at 12 m/s (paper Fig. 14):
surge 1 m at 0.1 Hz and pitch 1 deg at 0.036 Hz about the system's CoM, with the three
control strategies of Table 3; prints the aerodynamic damping (the thrust in phase with
the hub velocity) and writes the loops to fig14_thrust_loops_*.png. With
``--dynamic-inflow`` the rotor's induction lags the loads (Øye's filter, AeroDyn's
DBEMT; docs/paper-comparison-notes.md, "With dynamic inflow").

Run: .venv/bin/python examples/04_imposed_motion_damping.py [--dynamic-inflow]
"""

import sys

from fowtsim.cases.imposed_study import imposed_motion_study
from fowtsim.io.turbines import load_turbine
from fowtsim.plots.floating import plot_thrust_loops

study = imposed_motion_study(load_turbine("IEA-15-240-RWT"), 12.0, dynamic_inflow="--dynamic-inflow" in sys.argv)
print(f"the rotor's own dF/dV at fixed speed and pitch: {study.rotor_damping / 1e3:.0f} kN s/m")
for dof, frequency in study.frequency.items():
    runs, labels = [], []
    for (d, name), c in study.damping.items():
        if d != dof:
            continue
        print(f"{dof:>5} {name:>12}: aerodynamic damping {c / 1e3:8.1f} kN s/m")
        runs.append(study.runs[(d, name)])
        labels.append(f"{name} ({c / 1e3:.0f} kN s/m)")
    print("wrote", plot_thrust_loops(runs, labels, f"fig14_thrust_loops_{dof}.png", start=8 / frequency,
                                     title=f"imposed {dof}, {study.wind_speed:g} m/s"))
