# One hour of the DLC 1.6 sea state used in the paper's Table 6 (Hs 8.5 m, Tp 13.1 s), platform only.
name: jonswap-Hs8.5-Tp13.1
platform: VolturnUS-S
mass: paper-table1
duration: 1 h
dt: auto                  # Tp / 200 = 0.0655 s
waves: {kind: jonswap, hs: 8.5 m, tp: 13.1 s, gamma: 2.75, seed: 1}
hydro: {drag: members}
mooring: {model: quasi-static}
output: {statistics_after: 120 s}
