# Paper Section 4.2.4, Table 6: the modified strategy against three conventional ones
# (inflow-wind operating point: omega_des 0.3, the detuned 0.2 and 0.04) in DLC 1.6 at
# 12 m/s (IEC class B turbulence, JONSWAP Hs 8.5 m, Tp 13.1 s, gamma 2.75), one hour,
# Table-1 mass, statistics after 300 s, with three seeds (wind and waves). 12 one-hour
# cases. The rotor closest to OpenFAST's deck: dynamic inflow (Øye, AeroDyn DBEMT) and
# unsteady airfoil aerodynamics (Hansen-Gaunaa-Madsen, UA_Mod 4; issue 12): compare with
# table6.yaml and table6_dynamic_inflow.yaml.
kind: sweep
name: table6_di_ua
base:
  kind: floating-turbine
  mass: paper-table1
  duration: 1 h
  waves: {kind: jonswap, hs: 8.5 m, tp: 13.1 s, gamma: 2.75, seed: 1, ramp: 60 s}
  wind: {kind: turbulent, mean: 12 m/s, class: B, shear: 0.14, seed: 1}
  thrust_ramp: 60 s
  rotor: {inflow: dynamic, unsteady_aero: hgm}
  output: {statistics_after: 300 s, plots: false}
rows:
  - {wind.seed: 1, waves.seed: 1}
  - {wind.seed: 2, waves.seed: 2}
  - {wind.seed: 3, waves.seed: 3}
matrix:
  control:
    - {strategy: conventional}
    - {strategy: detuned}
    - {strategy: detuned, parameters: {pitch_omega: 0.04}}
    - {strategy: modified}
