# What c means (issue 12): the production's PD runs at c = 0.1 and 0.3 with the disc's surface at R
# (ring_offset -0.5: the outer ring half a spacing inside R) instead of the outer ring at R. If c_eff
# (the Gibbs radius of the measured fluid density, src/run/README.md) is what c means, mu_r
# against c_eff collapses onto the production's. Same N, steps, seeds and placement rule.
#   nice -n 19 suspension campaign tables/scenes/production-ring-offset.yaml
name: production-ring-offset
methods: [pd]
fluid_particles: 10000
# mu0 (c = 0) from production's c = 0 runs r1-r3 instead of running them again: the same runs by seed
# (run_seed ignores the campaign's name) and set-up (this scene differs from production.yaml only in keys that
# act on discs alone; the campaign checks each borrowed file and refuses one that differs otherwise);
# campaign/README.md "mu0 from another campaign". The mu0 error is then shared with production.
mu0_from: production
concentrations: [0.1, 0.3]
realizations: 3
steps: 150000
max_steps: 900000
threads_per_run: 1
checkpoint_interval: 300
base:
  sample_interval: 100     # steps between samples of the series (1.5 model time; tau_int >= 300): see tables/README.md "Session 9"
  profile_interval: 10     # the profile every 10 steps: its noise is the bins' fast thermal noise (tables/README.md "Session 9")
  placement: packed
  ring_offset: -0.5
  disc_wall: repulsive    # session 11: as the production (tables/README.md "Session 11")
output_directory: ..
fit:
  bootstrap_samples: 200
  closure_from: pd
