# Issue 16, why SPH (no-slip) lies above PD at c = 0.15-0.25 at N = 1e4 (tables/README.md "Session 11"):
# the same comparison at N = 2500 (R = 2.5 a instead of 4.9 a), both methods, three placements each.
# Hypothesis (from the fixed-disc drag, tables/README.md "SPH no-slip checks"): the SPH fluid is layered
# in the pure channel (mu0 = 0.916 mu_model) and disordered next to discs, more resistive there by a factor
# that grows with N at fixed Re (1.18 at N = 2500, 1.39 at 1e4 against Stokes). Then SPH's mu_r(0.15)
# moves towards PD's at the smaller N; if it does not, the excess has another cause.
#   nice -n 19 suspension campaign tables/scenes/methods-N2500.yaml     -> tables/methods-N2500.*
name: methods-N2500
methods: [pd, sph]
fluid_particles: 2500
concentrations: [0.15, 0.3]
realizations: 3
steps: 150000
steps_per_method: {sph: 75000}
max_steps: 900000
threads_per_run: 1
checkpoint_interval: 300
base:
  sample_interval: 100
  placement: packed
per_method:
  pd: {profile_interval: 10}
  sph: {wall_clearance: 0.5, solid_boundary: no-slip}
output_directory: ..
fit:
  bootstrap_samples: 200
  max_concentration: 0.5
