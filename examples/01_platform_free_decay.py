"""Free decay of the VolturnUS-S: natural periods and damping ratios (issue: platform).

Run: .venv/bin/python examples/01_platform_free_decay.py
"""

from fowtsim.io.platforms import load_platform, paper_table1_mass
from fowtsim.sim.drivers import free_decay

platform = load_platform("VolturnUS-S")
for mass_name, mass in (("deck", None), ("paper Table 1", paper_table1_mass(platform))):
    for dof, amplitude, duration in (("surge", 10.0, 1500.0), ("heave", 3.0, 300.0), ("pitch", 4.0, 400.0)):
        _, result = free_decay(platform, dof, amplitude, duration=duration, dt=0.05, mass=mass)
        print(f"{mass_name:>14} {dof:>6}: T = {result['period_s']:7.2f} s, "
              f"f = {result['frequency_hz']:.4f} Hz, zeta = {result['damping_ratio']:.4f}")
