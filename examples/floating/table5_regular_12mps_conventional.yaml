# Paper Section 4.2.4, Table 5: steady 12 m/s, regular waves H 5 m, T 10 s; conventional
# controllers schedule on the inflow wind (omega_des 0.3 and 0.2 rad/s, and 0.04 rad/s).
kind: floating-turbine
name: table5_regular_12mps_conventional
mass: paper-table1
duration: 700 s
waves: {kind: regular, height: 5 m, period: 10 s, ramp: 100 s}
wind: {kind: steady, mean: 12 m/s, shear: 0.0}
control:
  strategy: conventional
thrust_ramp: 100 s
output: {statistics_after: 400 s}
