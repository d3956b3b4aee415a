# The modified strategy of Table 6 (DLC 1.6 at 12 m/s, seeds 1-3) with its hub-velocity
# filter at the platform-pitch frequency (0.22 rad/s, as ROSCO filters its floating
# feedback) and at 0.5 rad/s (default 1 rad/s): docs/paper-comparison-notes.md, "Near
# rated: where the modified strategy's platform pitch comes from". 6 one-hour cases.
kind: sweep
name: table6_hub_filter
base:
  kind: floating-turbine
  mass: paper-table1
  duration: 1 h
  waves: {kind: jonswap, hs: 8.5 m, tp: 13.1 s, gamma: 2.75, seed: 1, ramp: 60 s}
  wind: {kind: turbulent, mean: 12 m/s, class: B, shear: 0.14, seed: 1}
  thrust_ramp: 60 s
  output: {statistics_after: 300 s, plots: false}
rows:
  - {wind.seed: 1, waves.seed: 1}
  - {wind.seed: 2, waves.seed: 2}
  - {wind.seed: 3, waves.seed: 3}
matrix:
  control:
    - {strategy: modified, parameters: {hub_velocity_filter: 0.22}}
    - {strategy: modified, parameters: {hub_velocity_filter: 0.5}}
