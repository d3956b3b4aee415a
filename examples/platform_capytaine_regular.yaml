# The regular-wave case with the hydrodynamic database computed by Capytaine on a mesh
# of the platform members (first run: about 1-2 minutes on 2 cores; then from the cache).
name: regular-H5-T10-capytaine
platform: VolturnUS-S
mass: paper-table1
duration: 300 s
dt: auto
waves: {kind: regular, height: 5 m, period: 10 s, ramp: 50 s}
hydro: {drag: members, database: capytaine, panel_size: 2.5 m, omega_step: 0.1, omega_max: 2.5}
mooring: {model: quasi-static}
