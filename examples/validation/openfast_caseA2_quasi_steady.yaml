# OpenFAST v5.0 reference case A2 (../shared/validation/openfast/, README there): the IEA-15
# UMaineSemi deck with ROSCO 2.10.6 (Fl_Mode 2), steady uniform 12 m/s, regular Airy waves
# H 5 m, T 10 s from t = 0, rigid blades and tower, HydroDyn's WAMIT potential flow with
# AddBQuad viscous damping; AeroDyn with quasi-steady BEM (DBEMT_Mod 0, UA_Mod 0, no tower
# influence). Statistics over the last 300 s, as the reference's.
kind: floating-turbine
name: openfast_caseA2_quasi_steady
mass: deck
duration: 600 s
dt: 0.025 s
waves: {kind: regular, height: 5 m, period: 10 s}
wind: {kind: steady, mean: 12 m/s, shear: 0.0}
hydro: {drag: quadratic}
rotor: {blade: curved, inflow: quasi-steady}
control: {strategy: rosco, wind_signal: hub}
output: {statistics_after: 300 s}
