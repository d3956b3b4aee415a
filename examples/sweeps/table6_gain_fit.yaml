# The detuned 0.04 and the modified strategy of Table 6 (DLC 1.6 at 12 m/s, seeds 1-3) with
# the pitch gains' near-rated line (Eqs. 16-17 replaced below V_rated + gain_fit_low by the
# line fitted over V_rated + gain_fit_low .. gain_fit_high) as by default (2 .. 6 m/s above
# rated) and without it (gain_fit_low 0: Eqs. 16-17 at every point above rated):
# docs/paper-comparison-notes.md, "Near rated: where the modified strategy's platform pitch
# comes from". 12 one-hour cases.
kind: sweep
name: table6_gain_fit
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
    - {strategy: detuned, parameters: {pitch_omega: 0.04}}
    - {strategy: detuned, parameters: {pitch_omega: 0.04, gain_fit_low: 0}}
    - {strategy: modified}
    - {strategy: modified, parameters: {gain_fit_low: 0}}
