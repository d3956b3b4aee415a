# The modified strategy of Table 6 (DLC 1.6 at 12 m/s, seeds 1-3) with a washout
# (first-order high-pass, 0.1 and 0.2 rad/s) on the hub velocity its k_beta/k_tau
# feedback sees (default: none): between the modified strategy and the same controller
# without feedback, the detuned 0.04 one. docs/paper-comparison-notes.md, "The
# feedback's frequency shaping". 6 one-hour cases.
kind: sweep
name: table6_washout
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
    - {strategy: modified, parameters: {hub_velocity_washout: 0.1}}
    - {strategy: modified, parameters: {hub_velocity_washout: 0.2}}
