# Resolution (issue 12): the production's PD runs at the paper's N = 4e4 (200 x 200, R = 9.8 a),
# ring_offset -0.5, c = [0.1, 0.3], three placements. Steps scaled with N from the production's
# 1.5e5 at 1e4 (the viscous relaxation time in steps grows as N): 6e5, continued up to 3.3e6 (session 7: a
# window of 20 tau_int at the hydrodynamic floor rho_s L^2/(12 mu_s) ~ 860 model time, campaign/README.md).
# Cost: ~25 min per run on a free core.
#   nice -n 19 suspension campaign tables/scenes/production-N40000-ring-offset.yaml
name: production-N40000-ring-offset
methods: [pd]
fluid_particles: 40000
# mu0 (c = 0) from production-N40000's c = 0 runs r1-r3 instead of running them again: the same runs by seed
# (run_seed ignores the campaign's name) and set-up (this scene differs from production-N40000.yaml only in keys that
# act on discs alone; the campaign checks each borrowed file and refuses one that differs otherwise);
# campaign/README.md "mu0 from another campaign". The mu0 error is then shared with production-N40000.
mu0_from: production-N40000
concentrations: [0.1, 0.3]
realizations: 3
steps: 600000
max_steps: 3300000
threads_per_run: 1
checkpoint_interval: 300
base:
  sample_interval: 200     # steps between samples of the series (1.5 model time: dt halves at 4e4); see tables/README.md "Session 9"
  profile_interval: 20     # the profile every 20 steps (0.15 model time, as 10 at N = 1e4)
  placement: packed
  ring_offset: -0.5
  disc_wall: repulsive    # session 11: as the production (tables/README.md "Session 11")
output_directory: ..
fit:
  bootstrap_samples: 200
  closure_from: pd
