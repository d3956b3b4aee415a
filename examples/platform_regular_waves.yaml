# Regular waves of the paper's Section 4.2.2.1 (H = 5 m, T = 10 s), platform only.
name: regular-H5-T10
platform: VolturnUS-S
mass: paper-table1        # the paper's Table 1 mass properties
duration: 600 s
dt: auto                  # T / 200 = 0.05 s
waves: {kind: regular, height: 5 m, period: 10 s, heading: 0 deg}
hydro: {drag: members}
mooring: {model: quasi-static}
output: {statistics_after: 300 s}
