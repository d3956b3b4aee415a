"""The model families a case can choose from, each named once: the case schema, the
command line and the case reference are generated from these tuples, and the modules that
implement a family check their input against them. Plain data, no imports, so the
command line can build its options without loading the compiled kernels.
"""

from __future__ import annotations

DOF_NAMES = ("surge", "sway", "heave", "roll", "pitch", "yaw")
# sea states (fowtsim.waves)
WAVE_KINDS = ("still", "regular", "jonswap")
# viscous drag: Morison on the members (the paper), HydroDyn's quadratic matrix, none (fowtsim.sim.platform)
DRAG_MODELS = ("members", "quadratic", "none")
# mooring: quasi-static catenaries, dynamic MoorDyn lines, none
MOORING_MODELS = ("quasi-static", "moordyn", "none")
# hydrodynamic database: the deck's WAMIT files, Capytaine on a mesh of the members
HYDRO_DATABASES = ("wamit", "capytaine")
# system mass: the OpenFAST deck's, or the paper's Table 1
MASS_PRESETS = ("deck", "paper-table1")
# wind: uniform or sheared steady, IEC Kaimal turbulence, a TurbSim .bts file (fowtsim.wind)
WIND_KINDS = ("steady", "turbulent", "bts")
# the turbulence's period: rounded up to a fast FFT length (as TurbSim), or duration / dt exactly (generator 1)
TURBULENCE_PERIODS = ("smooth", "exact")
# IEC 61400-1 NTM reference turbulence intensity I_ref per class
TURBULENCE_CLASSES = {"A+": 0.18, "A": 0.16, "B": 0.14, "C": 0.12}
# the controller's wind signal: hub-height (HHwind) or rotor-disk averaged (RAwind, Eq. 33)
WIND_SIGNALS = ("hub", "rotor_average")
# the paper's strategies (fowtsim.control.strategies.STRATEGIES), ROSCO, a user's class
PAPER_STRATEGIES = ("baseline", "const_kbeta", "modified", "conventional", "detuned")
CONTROL_STRATEGIES = (*PAPER_STRATEGIES, "rosco", "python")
# the blade: straight along the coned pitch axis (the paper), or with precurve and presweep (fowtsim.aero.rotor)
BLADE_GEOMETRIES = ("straight", "curved")
# the rotor's induction: quasi-steady BEMT (the paper), or Øye's dynamic inflow (fowtsim.aero.dynamic_inflow)
INFLOW_MODELS = ("quasi-steady", "dynamic")
# the blade sections: static polars (the paper), or Hansen-Gaunaa-Madsen unsteady aerodynamics (fowtsim.aero.unsteady_airfoil)
UNSTEADY_AERO_MODELS = ("none", "hgm")

# IEC 61400-1 class I reference wind speed V_ref [m/s]: no operating condition of any class
# lies above it (cut-out is 25 m/s for the IEA 15 MW); a larger mean wind is a typing error
MAX_MEAN_WIND_SPEED = 50.0
