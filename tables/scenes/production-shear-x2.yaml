# Shear rate (issue 12): the production's PD runs at c = 0.3 and 0.45 with the body force x 2
# (body_force = 5.16e-05, the default 2.58e-5 x 2; the wall shear rate scales with it). A Newtonian
# suspension gives the same mu_r; a shear-thinning or -thickening one does not.
#   nice -n 19 suspension campaign tables/scenes/production-shear-x2.yaml
name: production-shear-x2
methods: [pd]
fluid_particles: 10000
concentrations: [0.3, 0.45]
realizations: 3
steps: 150000
max_steps: 900000
threads_per_run: 1
checkpoint_interval: 300
base:
  sample_interval: 100     # steps between samples of the series (1.5 model time; tau_int >= 300): see tables/README.md "Session 9"
  profile_interval: 10     # the profile every 10 steps: its noise is the bins' fast thermal noise (tables/README.md "Session 9")
  placement: packed
  body_force: 5.16e-05
  disc_wall: repulsive    # session 11: as the production (tables/README.md "Session 11")
output_directory: ..
fit:
  bootstrap_samples: 200
  closure_from: pd
