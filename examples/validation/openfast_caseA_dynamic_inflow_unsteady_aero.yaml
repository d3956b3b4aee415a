# OpenFAST v5.0 reference case A (../shared/validation/openfast/): the deck as it ships,
# AeroDyn with dynamic inflow (DBEMT_Mod 2) and unsteady airfoil aerodynamics (UA_Mod 3),
# the tower's potential flow, shadow and drag. fowtsim: Øye's dynamic inflow (DBEMT_Mod 2's
# time constants) and the Hansen-Gaunaa-Madsen unsteady airfoil model (UA_Mod 4), no tower
# influence; otherwise as case A2 (openfast_caseA2_quasi_steady.yaml). The closest fowtsim
# model of the deck's own physics.
kind: floating-turbine
name: openfast_caseA_dynamic_inflow_unsteady_aero
mass: deck
duration: 600 s
dt: 0.025 s
waves: {kind: regular, height: 5 m, period: 10 s}
wind: {kind: steady, mean: 12 m/s, shear: 0.0}
hydro: {drag: quadratic}
rotor: {blade: curved, inflow: dynamic, unsteady_aero: hgm}
control: {strategy: rosco, wind_signal: hub}
output: {statistics_after: 300 s}
