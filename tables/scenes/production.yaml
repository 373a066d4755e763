# The production table of issue 12 (PD), from session 11 with disc_wall: repulsive (the paper's law, which holds
# discs at the walls, is production-disc-wall-paper.yaml): N = 1e4 (100 x 100, R = L/20 = 4.9 a), c = 0, 0.05, ..., 0.6,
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
name: production
methods: [pd]
fluid_particles: 10000
realizations: 10
steps: 150000
max_steps: 900000
threads_per_run: 1
checkpoint_interval: 300
base:
  sample_interval: 100     # steps between samples of the series (1.5 model time; tau_int >= 300): see tables/README.md "Session 9"
  profile_interval: 10     # the profile every 10 steps: its noise is the bins' fast thermal noise (tables/README.md "Session 9")
  placement: packed
  # the disc-wall law (tables/README.md "Session 11"): member-wall pairs by the disc-disc law, repulsive only
  disc_wall: repulsive
output_directory: ..
fit:
  bootstrap_samples: 1000
  closure_from: pd
  scale_errors: true
  concentration_axis: effective
  # Each measured once, at a few c, by a campaign of its own (tables/scenes/production-*.yaml);
  # the difference from this table is carried into syst_total and the parameters' systematic.
  systematics:
    resolution: [production-N40000]
    shear_rate: [production-shear-x0.5, production-shear-x2]
    concentration_definition: [production-ring-offset]
  comparisons:
    lattice: [production-lattice]
    resolution_ring_offset: [production-N40000-ring-offset]
    disc_wall: [production-disc-wall-paper]
