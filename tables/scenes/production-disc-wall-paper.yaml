# The PD production as it ran in sessions 9-11 with the paper's disc-wall law (disc_wall: paper: the full
# eq. (6) between disc members and the wall rows), renamed from `production` in session 11 when the production
# switched to disc_wall: repulsive (tables/README.md "Session 11": the attraction holds discs at the walls; at
# c = 0.1 one of three placements kept two discs there for its whole window, +27 % in mu_s). Its runs are the
# same files (tables/production-disc-wall-paper.runs/, moved from production.runs/; the campaign name is not
# part of a run's scene), cut to the three placements r1-r3 it holds at every c; the production compares
# against it (fit.comparisons.disc_wall).
# The production table of issue 12 (PD): N = 1e4 (100 x 100, R = L/20 = 4.9 a), c = 0, 0.05, ..., 0.6,
# ten placements per c, every placement `packed` (random dense configurations by compression and
# hard-disc Monte Carlo, libsuspension/src/rigid/README.md): one placement rule at every c, an
# equilibrium hard-disc ensemble (random sequential addition is not one above c ~ 0.3), and ten
# configurations that differ at 0.45-0.6 where the paper's square lattice gave five identical ones.
#
# Why ten placements at N = 1e4 rather than five at 4e4: the issue-6 table's error budget is dominated
# by the placement spread (tables/README.md, "error against cost": a placement buys more than the same
# CPU in steps or resolution), and one N = 4e4 run costs the CPU of ~16 runs at 1e4. The resolution
# systematic is measured separately (production-N40000.yaml) and carried into the budget.
# Steps: 1.5e5 (2300 model time units), continued from the checkpoint up to 9e5 (session 7: 20 tau_int at the
# hydrodynamic floor rho_s L^2/(12 mu_s) = 432 model time for the pure fluid needs ~7e5) until the steady
# window holds >= 20 tau_int of v_av (acceptance, libsuspension/src/campaign/README.md).
# Cost (measured, sessions 6-7): ~20 min of a loaded core per 4.5e5 steps; the pure-fluid and dilute runs need
# ~7e5-9e5 steps, the dense ones fewer (shorter tau_int): ~25 CPU-hours at 8.6e6 particle-steps/s.
#   nice -n 19 suspension campaign tables/scenes/production.yaml     -> tables/production.*
name: production-disc-wall-paper
methods: [pd]
fluid_particles: 10000
realizations: 3
steps: 150000
max_steps: 900000
threads_per_run: 1
checkpoint_interval: 300
base:
  sample_interval: 100     # steps between samples of the series (1.5 model time; tau_int >= 300): see tables/README.md "Session 9"
  profile_interval: 10     # the profile every 10 steps: its noise is the bins' fast thermal noise (tables/README.md "Session 9")
  placement: packed
output_directory: ..
fit:
  bootstrap_samples: 1000
  closure_from: pd
  scale_errors: true
  concentration_axis: effective
