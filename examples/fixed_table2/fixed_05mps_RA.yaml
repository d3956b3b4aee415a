# Paper Table 2: bottom-fixed IEA 15 MW, turbulent wind 5 m/s, TI 20 %, RAwind control.
kind: fixed-turbine
name: fixed-05mps-RA
turbine: IEA-15-240-RWT
duration: 600 s
dt: 0.05 s
wind: {kind: turbulent, mean: 5 m/s, ti: 0.2, shear: 0.14, seed: 1}
control: {strategy: baseline, wind_signal: rotor_average}
output: {statistics_after: 60 s}
