# Regular waves with the dynamic lumped-mass mooring (MoorDyn, ~1.2 ms per step).
name: regular-H5-T10-moordyn
platform: VolturnUS-S
mass: paper-table1
duration: 300 s
dt: auto
waves: {kind: regular, height: 5 m, period: 10 s}
hydro: {drag: members}
mooring: {model: moordyn, moordyn_dt: 0.001 s}
