# The detuned 0.04 controller and the modified strategy of Table 6 (DLC 1.6 at 12 m/s,
# seeds 1-3) with the OpenFAST deck's own viscous damping of the hull (HydroDyn's AddBQuad,
# `hydro.drag: quadratic`) in place of the Morison drag of windIO's members (the default):
# does the platform-pitch ordering hinge on the hull's damping? docs/paper-comparison-notes.md,
# "Near rated: where the modified strategy's platform pitch comes from". 6 one-hour cases.
kind: sweep
name: table6_quadratic_drag
base:
  kind: floating-turbine
  mass: paper-table1
  duration: 1 h
  waves: {kind: jonswap, hs: 8.5 m, tp: 13.1 s, gamma: 2.75, seed: 1, ramp: 60 s}
  wind: {kind: turbulent, mean: 12 m/s, class: B, shear: 0.14, seed: 1}
  thrust_ramp: 60 s
  hydro: {drag: quadratic}
  output: {statistics_after: 300 s, plots: false}
rows:
  - {wind.seed: 1, waves.seed: 1}
  - {wind.seed: 2, waves.seed: 2}
  - {wind.seed: 3, waves.seed: 3}
matrix:
  control:
    - {strategy: detuned, parameters: {pitch_omega: 0.04}}
    - {strategy: modified}
