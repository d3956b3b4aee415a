# Paper Table 5 (steady 12 m/s, regular waves H 5 m, T 10 s, Table-1 mass, statistics after
# 400 s) with the rotor's four unsteady models: quasi-steady (the paper) or dynamic inflow
# (Øye, AeroDyn DBEMT), each with static polars (the paper) or unsteady airfoil
# aerodynamics (Hansen-Gaunaa-Madsen, UA_Mod 4; issue 12): does the ordering of the four
# strategies change? 16 cases of 700 s.
kind: sweep
name: table5_ua
base:
  kind: floating-turbine
  mass: paper-table1
  duration: 700 s
  waves: {kind: regular, height: 5 m, period: 10 s, ramp: 100 s}
  wind: {kind: steady, mean: 12 m/s, shear: 0.0}
  thrust_ramp: 100 s
  output: {statistics_after: 400 s, plots: false}
rows:
  - {control: {strategy: conventional}}
  - {control: {strategy: detuned}}
  - {control: {strategy: detuned, parameters: {pitch_omega: 0.04}}}
  - {control: {strategy: modified}}
matrix:
  rotor.inflow: [quasi-steady, dynamic]
  rotor.unsteady_aero: [none, hgm]
