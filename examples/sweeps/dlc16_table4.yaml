# Paper Section 4.2.2.2, Table 4 (DLC 1.6 after Allen et al. 2020) with the three control
# strategies of Table 3: 7 x 3 one-hour cases of IEC class B turbulence and JONSWAP seas
# (Figs. 22-25). About 35 s per case on one core here; on 2 workers about 6 minutes.
kind: sweep
name: dlc16
base:
  kind: floating-turbine
  mass: paper-table1
  duration: 1 h
  waves: {kind: jonswap, gamma: 2.75, seed: 1, ramp: 60 s}
  wind: {kind: turbulent, class: B, shear: 0.14, seed: 1}
  thrust_ramp: 60 s
  output: {statistics_after: 300 s, plots: false}
rows:
  - {wind.mean: 8,  waves.hs: 8.0, waves.tp: 12.7}
  - {wind.mean: 10, waves.hs: 8.1, waves.tp: 12.8}
  - {wind.mean: 12, waves.hs: 8.5, waves.tp: 13.1}
  - {wind.mean: 14, waves.hs: 8.5, waves.tp: 13.1}
  - {wind.mean: 16, waves.hs: 9.8, waves.tp: 14.1}
  - {wind.mean: 18, waves.hs: 9.8, waves.tp: 14.1}
  - {wind.mean: 20, waves.hs: 9.8, waves.tp: 14.1}
matrix:
  control.strategy: [baseline, const_kbeta, modified]
