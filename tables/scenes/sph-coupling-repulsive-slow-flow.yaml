# SPH disc-fluid coupling experiment (libsuspension/src/methods/sph/README.md "Disc-fluid coupling"): the slow-flow extreme case (alpha/10, g/10, c = 0.3,
# N = 4900; full coupling gives mu_r = 10.4) with (6) truncated at r = a.
method: sph
fluid_particles: 4900
concentration: 0.3
steps: 300000
seed: 7
threads: 1
checkpoint_interval: 120
alpha: 0.05
body_force: 6.0e-6
disc_fluid: {cutoff: 1}
# Run: suspension run tables/scenes/sph-coupling-repulsive-slow-flow.yaml -o OUT.h5
