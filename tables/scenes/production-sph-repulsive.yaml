# The production SPH campaign (production.yaml: N = 1e4, c = 0 ... 0.6, five placements,
# 7.5e4 steps, wall clearance 0.5 a) with the disc-fluid force (6) truncated at r = a
# (disc_fluid.cutoff: 1, the repulsive branch only; libsuspension/src/methods/sph/README.md
# "Disc-fluid coupling"): the variant in which the attraction of (6) does not bind fluid
# layers to the rings. Same seeds as production.yaml, hence the same placements: its
# realizations 1-3 are the production's first three. Not the paper's model; run after
# production.yaml (39 runs, ~1.7 CPU-hours at 1 thread; realizations: 5 extends it to the
# production's five and keeps the finished runs).
#   suspension campaign tables/scenes/production-sph-repulsive.yaml   -> tables/production-sph-repulsive.*
name: production-sph-repulsive
methods: [sph]
fluid_particles: 10000
realizations: 3
steps: 75000
threads_per_run: 1
checkpoint_interval: 300
per_method:
  sph: {wall_clearance: 0.5, disc_fluid: {cutoff: 1}}
output_directory: ..
fit:
  bootstrap_samples: 1000
  # The production's fit settings, so that the two SPH fits compare: c <= 0.5, errors scaled
  # by sqrt(chi2/dof) (production.yaml).
  max_concentration: 0.5
  scale_errors: true
