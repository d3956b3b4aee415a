# ROSCO (libdiscon.so from the rosco package, UMaineSemi DISCON.IN) on the fixed turbine, steady 12 m/s.
kind: fixed-turbine
name: fixed-12mps-rosco
duration: 200 s
dt: 0.05 s
wind: {kind: steady, mean: 12 m/s, shear: 0.0}
control: {strategy: rosco, wind_signal: hub}
