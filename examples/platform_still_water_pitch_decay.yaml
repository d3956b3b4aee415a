# Platform pitch free decay in still water, started 4 deg from the static equilibrium.
name: still-water-pitch-decay
platform: VolturnUS-S
mass: deck
duration: 400 s
dt: 0.05 s
waves: {kind: still}
hydro: {drag: members}
mooring: {model: quasi-static}
initial: {pitch: 4 deg}
