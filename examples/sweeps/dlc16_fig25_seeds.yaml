# Paper Section 4.2.2.2, Fig. 25: the overspeed ratio of the constant k_beta and the
# modified strategies over the DLC 1.6 cases of Table 4, with three seeds (wind and waves)
# each: 7 x 3 x 2 one-hour cases.
kind: sweep
name: fig25
base:
  kind: floating-turbine
  mass: paper-table1
  duration: 1 h
  waves: {kind: jonswap, gamma: 2.75, seed: 1, ramp: 60 s}
  wind: {kind: turbulent, class: B, shear: 0.14, seed: 1}
  thrust_ramp: 60 s
  output: {statistics_after: 300 s, plots: false}
rows:
  - {wind.mean: 8, waves.hs: 8.0, waves.tp: 12.7, wind.seed: 1, waves.seed: 1}
  - {wind.mean: 10, waves.hs: 8.1, waves.tp: 12.8, wind.seed: 1, waves.seed: 1}
  - {wind.mean: 12, waves.hs: 8.5, waves.tp: 13.1, wind.seed: 1, waves.seed: 1}
  - {wind.mean: 14, waves.hs: 8.5, waves.tp: 13.1, wind.seed: 1, waves.seed: 1}
  - {wind.mean: 16, waves.hs: 9.8, waves.tp: 14.1, wind.seed: 1, waves.seed: 1}
  - {wind.mean: 18, waves.hs: 9.8, waves.tp: 14.1, wind.seed: 1, waves.seed: 1}
  - {wind.mean: 20, waves.hs: 9.8, waves.tp: 14.1, wind.seed: 1, waves.seed: 1}
  - {wind.mean: 8, waves.hs: 8.0, waves.tp: 12.7, wind.seed: 2, waves.seed: 2}
  - {wind.mean: 10, waves.hs: 8.1, waves.tp: 12.8, wind.seed: 2, waves.seed: 2}
  - {wind.mean: 12, waves.hs: 8.5, waves.tp: 13.1, wind.seed: 2, waves.seed: 2}
  - {wind.mean: 14, waves.hs: 8.5, waves.tp: 13.1, wind.seed: 2, waves.seed: 2}
  - {wind.mean: 16, waves.hs: 9.8, waves.tp: 14.1, wind.seed: 2, waves.seed: 2}
  - {wind.mean: 18, waves.hs: 9.8, waves.tp: 14.1, wind.seed: 2, waves.seed: 2}
  - {wind.mean: 20, waves.hs: 9.8, waves.tp: 14.1, wind.seed: 2, waves.seed: 2}
  - {wind.mean: 8, waves.hs: 8.0, waves.tp: 12.7, wind.seed: 3, waves.seed: 3}
  - {wind.mean: 10, waves.hs: 8.1, waves.tp: 12.8, wind.seed: 3, waves.seed: 3}
  - {wind.mean: 12, waves.hs: 8.5, waves.tp: 13.1, wind.seed: 3, waves.seed: 3}
  - {wind.mean: 14, waves.hs: 8.5, waves.tp: 13.1, wind.seed: 3, waves.seed: 3}
  - {wind.mean: 16, waves.hs: 9.8, waves.tp: 14.1, wind.seed: 3, waves.seed: 3}
  - {wind.mean: 18, waves.hs: 9.8, waves.tp: 14.1, wind.seed: 3, waves.seed: 3}
  - {wind.mean: 20, waves.hs: 9.8, waves.tp: 14.1, wind.seed: 3, waves.seed: 3}
matrix:
  control.strategy: [const_kbeta, modified]
