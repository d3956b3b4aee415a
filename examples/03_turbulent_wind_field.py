"""An IEC class B field at 12 m/s for 10 minutes, written as a TurbSim .bts file that
OpenFAST's InflowWind reads, with its hub-height and rotor-averaged series.

Run: .venv/bin/python examples/03_turbulent_wind_field.py
"""

from pathlib import Path

import numpy as np

from fowtsim.io.turbsim import TurbSimGrid, write_bts
from fowtsim.wind.field import rotor_average_series
from fowtsim.wind.turbulence import TurbulenceSpec, generate_turbulence

spec = TurbulenceSpec(mean_speed=12.0, duration=600.0, dt=0.05, turbulence_class="B", seed=7)
field = generate_turbulence(spec)
hh, ra = rotor_average_series(field, spec.hub_height, 3.97, 120.97)
out = Path("results/examples")
out.mkdir(parents=True, exist_ok=True)
write_bts(TurbSimGrid(y=field.y, z=field.z, dt=field.dt, u=field.u, hub_height=spec.hub_height,
                      hub_speed=spec.mean_speed, tower=np.zeros((field.n_steps, 0, 3), np.float32),
                      z_tower=np.zeros(0), periodic=True), out / "iec_B_12mps.bts")
print(f"HHwind std {hh.std():.3f} m/s, RAwind std {ra.std():.3f} m/s; wrote {out / 'iec_B_12mps.bts'}")
