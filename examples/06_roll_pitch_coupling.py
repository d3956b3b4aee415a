"""The rotor couples the platform's roll and pitch (issue 10, the stability map above
22 m/s): the rotor's damping matrix over (roll, pitch) from imposed harmonic motion at
the hull's pitch frequency, with the controller in the loop, and the damping ratios it
gives the two modes that share that frequency (VolturnUS-S is symmetric: roll and pitch
have one period, 28.3 s here).

Imposed pitch makes a side force (the disk's top and bottom see different axial
velocities, as in vertical shear), so a roll moment in phase with the pitch rate; imposed
roll turns the disk about the shaft, which the rotor's speed and the pitch loop answer,
so a thrust and a pitch moment in phase with the roll rate. Where the strategy leaves the
platform little pitch damping of its own (the modified strategy, C_aero about 0 by
design), the product of the two cross terms can exceed the product of the diagonal ones:
one coupled mode is then driven by the rotor, whatever damps roll and pitch one by one.
docs/paper-comparison-notes.md ("Above 22 m/s") has the measurements.

Run: .venv/bin/python examples/06_roll_pitch_coupling.py [WIND_SPEED ...]
"""

import sys

import numpy as np

from fowtsim.cases.imposed_study import rotor_damping_matrix
from fowtsim.io.platforms import load_platform, paper_table1_mass
from fowtsim.io.turbines import load_turbine

FREQUENCY = 1 / 28.4  # Hz: the coupled free decay's pitch period at 24 m/s
turbine = load_turbine("IEA-15-240-RWT")
platform = load_platform("VolturnUS-S")
# rigid body (the paper's Table 1) plus the added mass at that frequency, roll and pitch
w = 2 * np.pi * FREQUENCY
added = np.array([[np.interp(w, platform.hydro.omega, platform.hydro.added_mass[:, i, j]) for j in (3, 4)]
                  for i in (3, 4)])
mass = paper_table1_mass(platform).matrix()[np.ix_([3, 4], [3, 4])] + added

winds = [float(x) for x in sys.argv[1:]] or [12.0, 24.0]
for wind_speed in winds:
    for name, parameters in (("modified", {}), ("detuned", {"pitch_omega": 0.04})):
        m = rotor_damping_matrix(turbine, wind_speed, name, parameters=parameters, frequency=FREQUENCY)
        c = m.damping / 1e6
        zeta = m.modal_damping_ratios(mass)
        label = name + (" 0.04" if parameters else "")
        print(f"{wind_speed:5.1f} m/s {label:12s} C [MN m s]: roll/roll {c[0, 0]:7.0f}  roll/pitch {c[0, 1]:7.0f}"
              f"  pitch/roll {c[1, 0]:7.0f}  pitch/pitch {c[1, 1]:7.0f}   rotor's modal damping ratios "
              f"{zeta[0]:+.4f} {zeta[1]:+.4f}")
