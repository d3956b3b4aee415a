# Paper Section 4.2.2.2, Table 4 case 3 (DLC 1.6): IEC class B turbulence at 12 m/s mean
# hub-height wind, JONSWAP Hs 8.5 m, Tp 13.1 s, gamma 2.75, one hour, dt = Tp / 200.
kind: floating-turbine
name: dlc16_12mps_const_kbeta
mass: paper-table1
duration: 1 h
waves: {kind: jonswap, hs: 8.5 m, tp: 13.1 s, gamma: 2.75, seed: 1, ramp: 60 s}
wind: {kind: turbulent, mean: 12 m/s, class: B, shear: 0.14, seed: 1}
control:
  strategy: const_kbeta
thrust_ramp: 60 s
output: {statistics_after: 300 s}
