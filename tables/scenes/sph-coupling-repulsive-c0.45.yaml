# SPH disc-fluid coupling experiment (libsuspension/src/methods/sph/README.md "Disc-fluid coupling"): the production's SPH c = 0.45 realization 1 (seed 45001)
# with (6) between ring and fluid particles truncated at r = a (repulsive branch only).
method: sph
fluid_particles: 10000
concentration: 0.45
steps: 75000
seed: 45001
threads: 1
checkpoint_interval: 120
wall_clearance: 0.5
disc_fluid: {cutoff: 1}
# Run: suspension run tables/scenes/sph-coupling-repulsive-c0.45.yaml -o OUT.h5
