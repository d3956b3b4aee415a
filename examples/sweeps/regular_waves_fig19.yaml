# Paper Section 4.2.2.1, Figs. 19-21: steady uniform wind 8-18 m/s and regular waves
# H 5 m, T 10 s with the three control strategies; statistics over 300 s (30 wave periods)
# after the transient. The baseline runs with an 8 deg/s pitch rate as in the paper.
kind: sweep
name: fig19
base:
  kind: floating-turbine
  mass: paper-table1
  duration: 700 s
  waves: {kind: regular, height: 5 m, period: 10 s, ramp: 100 s}
  wind: {kind: steady, mean: 12 m/s, shear: 0.0}
  thrust_ramp: 100 s
  output: {statistics_after: 400 s, plots: false}
rows:
  - {control.strategy: baseline, control.parameters.max_pitch_rate: 8.0}
  - {control.strategy: const_kbeta}
  - {control.strategy: modified}
matrix:
  wind.mean: [8, 10, 11, 12, 13, 14, 16, 18]
