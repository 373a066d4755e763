# The SPH campaign with `solid_boundary: no-slip` (issue 16; libsuspension/src/methods/sph/README.md "Solid
# boundary: no-slip"): walls and discs as SPH boundary particles (Adami, Hu & Adams 2012), no
# eq. (6) between fluid and solid. The PD production's system (production.yaml): N = 1e4, c = 0,
# 0.05, ..., 0.6, every placement `packed`, the same seeds (run seed = 1 + (r - 1) + 100 round(1000 c),
# so realizations 1-3 are the PD production's first three placements), and the same disc-wall
# clearance: SPH's wall_clearance 0.5 a is measured from the wall plane y = 0, PD's 1.0 a from the
# innermost wall row at -a0/2 (libsuspension/src/engine/README.md "Disc wall clearance").
#
# Acceptance (libsuspension/src/campaign/README.md): finished, steady state reliable, a steady window
# of >= 20 tau_int of v_av (tau_int never below the flux-mode floor rho_s L^2/(12 mu_s)); a run that
# falls short is continued from its checkpoint up to max_steps. For the pure no-slip fluid at
# N = 1e4 (mu0 = 0.916 nu rho0 = 0.98, L = 60, dt = 0.0308) the floor is ~300 model time, so
# 20 tau_int plus the ~3 viscous times of the start need ~2.3e5 steps: steps 7.5e4 (the SPH
# production's), max_steps 3e5 (denser c: larger mu_s, shorter floor, fewer steps).
#
# Cost, from this session's measured no-slip step rate at N = 1e4, one thread (tables/README.md "SPH
# no-slip checks"): 5.1e6 particle-steps per CPU-second for the pure fluid, 3.3-3.5e6 with a disc, so a
# 7.5e4-step run is 2.5-4 CPU-min; 39 runs (13 c x 3 realizations): 2.5 CPU-h if all are accepted at
# 7.5e4 steps, ~5 CPU-h at a mean of 1.5e5, 10 CPU-h if every run goes to 3e5 (wall time at nice 19
# on this shared machine: 3-6x the CPU time).
#   nice -n 19 suspension campaign tables/scenes/production-sph-no-slip.yaml   -> tables/production-sph-no-slip.*
name: production-sph-no-slip
methods: [sph]
fluid_particles: 10000
realizations: 3
steps: 75000
max_steps: 300000
threads_per_run: 1
checkpoint_interval: 300
base:
  sample_interval: 100     # steps between samples (1.5 model time in PD, 3.1 in SPH; tau_int >= 300): see tables/README.md "Session 9"
  placement: packed
per_method:
  sph: {wall_clearance: 0.5, solid_boundary: no-slip}
output_directory: ..
fit:
  bootstrap_samples: 1000
  # The SPH productions' fit settings (production-sph-repulsive.yaml), so that the fits compare:
  # c <= 0.5, errors scaled by sqrt(chi2/dof), the effective concentration axis (as production.yaml).
  max_concentration: 0.5
  scale_errors: true
  concentration_axis: effective
  # No `comparisons: [production]`: a comparison takes the same method from the other campaign
  # (src/campaign/budget.cpp), and production.h5 has PD only. The PD-against-SPH table and plot of
  # the issue go to tables/README.md from production.csv and production-sph-no-slip.csv.
