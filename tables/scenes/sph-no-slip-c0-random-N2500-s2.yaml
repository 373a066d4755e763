# Issue 16 (tables/README.md "SPH no-slip checks", Session 12): is a disordered SPH fluid more viscous than
# the layered one of the pure channel at the production's shear rate? sph-no-slip-c0-N2500.yaml (N = 2500, seed 1 there, seed 2 here (the second start),
# 3e4 steps, the body force of (8)) started from the lattice melted by hard-disc Monte Carlo
# (fluid_start: random; libsuspension/src/methods/sph/README.md "Disordered start") instead of the lattice.
# mu0 = /result/viscosity against the layered run's 1.9706 (0.9168 mu_model); the structure of the final
# state and of the snapshots by tests/sph/verification/fluid_structure.py OUT.h5 OUT.h5md.
#   nice -n 5 suspension run tables/scenes/sph-no-slip-c0-random-N2500-s2.yaml -o OUT.h5
method: sph
fluid_particles: 2500
concentration: 0
steps: 30000
seed: 2
threads: 1
checkpoint_interval: 120
wall_clearance: 0.5
solid_boundary: no-slip
fluid_start: random
snapshots: {interval: 2000}
