# Fig. 25 with the pitch loop's proportional gain bounded at zero (pitch_kp_min 0; Eq. (16)
# with omega_des 0.04 rad/s turns it negative above about 13 m/s) for both strategies, the
# modified one also with a 0.1 rad/s washout on its hub-velocity feedback:
# docs/paper-comparison-notes.md, "Bounding the pitch loop's proportional gain". 42 one-hour
# cases (about 7 minutes on 2 workers).
kind: sweep
name: fig25_kp_floor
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
  control:
    - {strategy: const_kbeta, parameters: {pitch_kp_min: 0}}
    - {strategy: modified, parameters: {pitch_kp_min: 0, hub_velocity_washout: 0.1}}
