# The detuned 0.04 and the modified strategy of Table 6 (DLC 1.6 at 12 m/s, seed 1) with the
# operating-point wind filter (the first-order filter on RAwind before the schedule is read)
# at 0.1, 0.5 (the default) and 2 rad/s: docs/paper-comparison-notes.md, "Near rated: where
# the modified strategy's platform pitch comes from". 6 one-hour cases.
kind: sweep
name: table6_wind_filter
base:
  kind: floating-turbine
  mass: paper-table1
  duration: 1 h
  waves: {kind: jonswap, hs: 8.5 m, tp: 13.1 s, gamma: 2.75, seed: 1, ramp: 60 s}
  wind: {kind: turbulent, mean: 12 m/s, class: B, shear: 0.14, seed: 1}
  thrust_ramp: 60 s
  output: {statistics_after: 300 s, plots: false}
matrix:
  control:
    - {strategy: detuned, parameters: {pitch_omega: 0.04, wind_filter: 0.1}}
    - {strategy: detuned, parameters: {pitch_omega: 0.04}}
    - {strategy: detuned, parameters: {pitch_omega: 0.04, wind_filter: 2.0}}
    - {strategy: modified, parameters: {wind_filter: 0.1}}
    - {strategy: modified}
    - {strategy: modified, parameters: {wind_filter: 2.0}}
