# The ISSUE-6 production scene, kept as it was (name: production): the scene of the tables/production.* files
# now committed, until the issue-12 production (scenes/production.yaml) replaces them (tables/README.md).
# The production table of issue 6: PD and SPH at N = 1e4 (100 x 100; R = L/20 = 4.9 a), c = 0,
# 0.05, ..., 0.6, five placements per c (random for c <= 0.4, square lattice above).
#
# Why N = 1e4: it is the smallest square N at which the c = 0.6 lattice fits with PD's
# placement gap of one a (N >= 8430), and where PD's discs are resolved well enough
# (tables/README.md: at N = 2500, R = 2.4 a, the table depends on the disc resolution).
# Steps: PD 1.5e5 (2300 model time units, about 4 viscous relaxation times rho L^2/(pi^2 mu0)
# of the pure fluid and more with discs), SPH 7.5e4 (its time step is twice PD's: the same
# model time). That is 0.3 of the paper-equivalent 5e5 PD steps at this N (2e6 x N/N0):
# what fits the 2-core machine in one session; production-pd.yaml is the longer PD variant.
# SPH wall clearance 0.5 a (default 1 a): the 9 x 9 lattice of c = 0.6 needs it at this N.
#
# Cost (measured throughput, tables/README.md): PD ~1e4 x 1.5e5 / 1.4e7 = 110 s per run,
# SPH ~1e4 x 7.5e4 / 7e6 = 110 s: 130 runs ~ 4 CPU-hours, ~2 hours on 2 free cores.
#   suspension campaign tables/scenes/production.yaml        -> tables/production.*
name: production
methods: [pd, sph]
fluid_particles: 10000
realizations: 5
steps: 150000
steps_per_method: {sph: 75000}
threads_per_run: 1
checkpoint_interval: 300
per_method:
  sph: {wall_clearance: 0.5}
output_directory: ..
fit:
  bootstrap_samples: 1000
  # The shipped closure is PD's: at this N the SPH suspension is raised by the attraction of
  # (6) between rings and fluid (libsuspension/src/methods/sph/README.md, "Disc-fluid coupling"), so
  # the methods disagree and a joint fit would describe neither; all fits are in the products.
  closure_from: pd
  # c = 0.55 and 0.6 are 9 x 9 lattices whose gaps hold a single fluid layer at this N: PD jams
  # there (tables/README.md, extreme cases); the fits stop at 0.5, the table keeps every c.
  max_concentration: 0.5
  # chi2/dof of every model is >> 1 at this N and these run lengths (within-run errors from
  # windows of 3-11 tau_int understate the scatter, and no closure describes the data within
  # them): the parameter errors and bootstrap intervals are scaled by sqrt(chi2/dof).
  scale_errors: true
