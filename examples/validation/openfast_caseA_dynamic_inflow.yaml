# OpenFAST v5.0 reference case A (../shared/validation/openfast/): the deck as it ships,
# AeroDyn with dynamic inflow (DBEMT_Mod 2); otherwise as case A2 (openfast_caseA2_quasi_steady.yaml).
# Dynamic inflow alone: OpenFAST's case A also runs unsteady airfoil aerodynamics (UA_Mod 3)
# and the tower's potential flow, shadow and drag. With fowtsim's unsteady airfoil model
# as well: openfast_caseA_dynamic_inflow_unsteady_aero.yaml; docs/validation.md says what
# each part is worth.
kind: floating-turbine
name: openfast_caseA_dynamic_inflow
mass: deck
duration: 600 s
dt: 0.025 s
waves: {kind: regular, height: 5 m, period: 10 s}
wind: {kind: steady, mean: 12 m/s, shear: 0.0}
hydro: {drag: quadratic}
rotor: {blade: curved, inflow: dynamic}
control: {strategy: rosco, wind_signal: hub}
output: {statistics_after: 300 s}
