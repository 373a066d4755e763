# Placements at high c (issue 12): the paper's square lattice at c = 0.45-0.6, to compare with the
# production's packed placements there (same N, steps, seeds). Lattice placements differ only in
# the velocities' seed: five runs of one configuration.
#   nice -n 19 suspension campaign tables/scenes/production-lattice.yaml
name: production-lattice
methods: [pd]
fluid_particles: 10000
# mu0 (c = 0) from production's c = 0 runs r1-r5 instead of running them again: the same runs by seed
# (run_seed ignores the campaign's name) and set-up (this scene differs from production.yaml only in keys that
# act on discs alone; the campaign checks each borrowed file and refuses one that differs otherwise);
# campaign/README.md "mu0 from another campaign". The mu0 error is then shared with production.
mu0_from: production
concentrations: [0.45, 0.5, 0.55, 0.6]
realizations: 5
steps: 150000
max_steps: 900000
threads_per_run: 1
checkpoint_interval: 300
base:
  sample_interval: 100     # steps between samples of the series (1.5 model time; tau_int >= 300): see tables/README.md "Session 9"
  profile_interval: 10     # the profile every 10 steps: its noise is the bins' fast thermal noise (tables/README.md "Session 9")
  placement: lattice
  disc_wall: repulsive    # session 11: as the production (tables/README.md "Session 11")
output_directory: ..
fit:
  bootstrap_samples: 200
  closure_from: pd
