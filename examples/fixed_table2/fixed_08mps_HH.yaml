# Paper Table 2: bottom-fixed IEA 15 MW, turbulent wind 8 m/s, TI 15 %, HHwind control.
kind: fixed-turbine
name: fixed-08mps-HH
turbine: IEA-15-240-RWT
duration: 600 s
dt: 0.05 s
wind: {kind: turbulent, mean: 8 m/s, ti: 0.15, shear: 0.14, seed: 1}
control: {strategy: baseline, wind_signal: hub}
output: {statistics_after: 60 s}
