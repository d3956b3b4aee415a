# Paper Section 4.2.1, Fig. 13: still water, steady uniform 12 m/s, the thrust ramped in
# over 100 s, pitch rate limit 8 deg/s; the baseline control shows the negative damping.
kind: floating-turbine
name: fig13_still_12mps_modified
mass: paper-table1
duration: 600 s
dt: 0.05 s
waves: {kind: still}
wind: {kind: steady, mean: 12 m/s, shear: 0.0}
control:
  strategy: modified
  parameters: {max_pitch_rate: 8.0}   # deg/s
thrust_ramp: 100 s
output: {statistics_after: 300 s}
