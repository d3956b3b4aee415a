# Paper Section 4.2.3, Figs. 26-29: the Table 4 sea states with the modified controller,
# once in IEC class B turbulence and once in steady uniform wind of the same mean speed,
# to separate the effect of turbulence (low-frequency pitch response, rotor-speed std).
kind: sweep
name: turb
base:
  kind: floating-turbine
  mass: paper-table1
  duration: 1 h
  waves: {kind: jonswap, gamma: 2.75, seed: 1, ramp: 60 s}
  wind: {kind: turbulent, class: B, shear: 0.14, seed: 1}
  control: {strategy: modified}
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
  wind.kind: [turbulent, steady]
