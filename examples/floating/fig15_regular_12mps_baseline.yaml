# Paper Section 4.2.2.1, Fig. 15: steady uniform 12 m/s and regular waves H 5 m, T 10 s
# (dt = T / 200); statistics over 300 s (30 wave periods) after the transient.
kind: floating-turbine
name: fig15_regular_12mps_baseline
mass: paper-table1
duration: 700 s
waves: {kind: regular, height: 5 m, period: 10 s, ramp: 100 s}
wind: {kind: steady, mean: 12 m/s, shear: 0.0}
control:
  strategy: baseline
  parameters: {max_pitch_rate: 8.0}   # deg/s, baseline only (Sec. 4.2.2.1)
thrust_ramp: 100 s
output: {statistics_after: 400 s}
