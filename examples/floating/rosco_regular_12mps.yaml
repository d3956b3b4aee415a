# The real ROSCO controller (the UMaineSemi DISCON shipped with the rosco package, with its
# floating feedback Fl_Mode) on the floating turbine: steady 12 m/s, regular waves.
kind: floating-turbine
name: rosco_regular_12mps
mass: paper-table1
duration: 700 s
waves: {kind: regular, height: 5 m, period: 10 s, ramp: 100 s}
wind: {kind: steady, mean: 12 m/s, shear: 0.0}
control: {strategy: rosco, wind_signal: hub}
thrust_ramp: 100 s
output: {statistics_after: 400 s}
