# OpenFAST v5.0 reference case A1 (../shared/validation/openfast/): quasi-steady induction
# (DBEMT_Mod 0) with unsteady airfoil aerodynamics (UA_Mod 3) and the tower's potential flow,
# shadow and drag; otherwise as case A2 (openfast_caseA2_quasi_steady.yaml). fowtsim runs
# the Hansen-Gaunaa-Madsen unsteady airfoil model (AeroDyn's UA_Mod 4) and no tower
# influence: docs/validation.md says what each part is worth.
kind: floating-turbine
name: openfast_caseA1_unsteady_aero
mass: deck
duration: 600 s
dt: 0.025 s
waves: {kind: regular, height: 5 m, period: 10 s}
wind: {kind: steady, mean: 12 m/s, shear: 0.0}
hydro: {drag: quadratic}
rotor: {blade: curved, inflow: quasi-steady, unsteady_aero: hgm}
control: {strategy: rosco, wind_signal: hub}
output: {statistics_after: 300 s}
