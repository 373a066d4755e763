# Issue 16 (tables/README.md "SPH no-slip checks", Session 12): is a disordered SPH fluid more viscous than
# the layered one of the pure channel at the production's shear rate? The pure fluid at N = 4900 (seed 1, 5e4
# steps as sph-fixed-disc-N4900.yaml, the body force of (8); no layered run at this N: its layered mu0 is taken
# as 0.9166 mu_model, the mean of N = 2500 and 1e4) started from the lattice melted by hard-disc Monte Carlo
# (fluid_start: random; libsuspension/src/methods/sph/README.md "Disordered start") instead of the lattice.
# mu0 = /result/viscosity against 0.9166 mu_model; the structure of the final
# state and of the snapshots by tests/sph/verification/fluid_structure.py OUT.h5 OUT.h5md.
#   nice -n 5 suspension run tables/scenes/sph-no-slip-c0-random-N4900.yaml -o OUT.h5
method: sph
fluid_particles: 4900
concentration: 0
steps: 50000
seed: 1
threads: 1
checkpoint_interval: 120
wall_clearance: 0.5
solid_boundary: no-slip
fluid_start: random
snapshots: {interval: 5000}
