# issue 16: the pure fluid at N = 2500 (the viscosity mu0 that normalises the fixed disc drag of
# sph-fixed-disc-N2500.yaml: the same N, seed and body force), 3e4 steps (~11 viscous times).
# solid_boundary: no-slip (libsuspension/src/methods/sph/README.md "Solid boundary: no-slip", issue 16): the
# production's SPH c = 0 realization 1 (seed 1, the same placement) with walls and discs as SPH boundary particles.
method: sph
fluid_particles: 2500
concentration: 0
steps: 30000
seed: 1
threads: 1
checkpoint_interval: 120
wall_clearance: 0.5
solid_boundary: no-slip
# Run: nice -n 19 suspension run tables/scenes/sph-no-slip-c0-N2500.yaml -o OUT.h5
