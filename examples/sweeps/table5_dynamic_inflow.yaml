# Paper Table 5 (steady 12 m/s, regular waves H 5 m, T 10 s, Table-1 mass, statistics after
# 400 s) with the rotor's quasi-steady induction (the paper) and with dynamic inflow (Øye's
# filter, AeroDyn's DBEMT; issue 12): does the ordering of the four strategies change?
# 8 cases of 700 s.
kind: sweep
name: table5_di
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
