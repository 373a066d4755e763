# Extreme cases for SPH (issue 6), the counterpart of extremes.yaml: does the SPH channel run
# to a sane result, or stop with a clear message? SPH's viscosity is an input (alpha of eq. 9),
# so unlike PD it can reach ten times the paper's Reynolds number at the paper's Mach number:
# nu / 10 (nu = (alpha/8 + beta) a_cut v_s: alpha and beta / 10) with g / 10 keeps the
# Poiseuille speed U = g L^2 / (8 nu) and makes Re = U L / nu ten times larger (its viscous
# relaxation time L^2 / (pi^2 nu) is ten times longer, hence more steps). Each case is one run plus a pure-fluid reference of the same keys, N and steps.
#   suspension campaign tables/scenes/extremes-sph.yaml     -> tables/extremes-sph.txt, .csv
name: extremes-sph
methods: [sph]
fluid_particles: 4900        # 70 x 70: R = L/20 = 3.5 a
steps: 50000                 # the model time of PD's 1e5 steps (SPH's dt is twice PD's)
threads_per_run: 1
checkpoint_interval: 120
output_directory: ..
cases:
  - name: jamming-c0.6-N1e4
    what: "c = 0.6 near jamming (9 x 9 lattice) at N = 1e4 with wall clearance 0.5 a, the production's steps"
    concentration: 0.6
    fluid_particles: 10000
    steps: 75000
    keys: {wall_clearance: 0.5}
  - name: density-ratio-10
    what: "rho_p/rho_f = 10 (the paper: 2) at c = 0.3"
    concentration: 0.3
    keys: {density_ratio: 10}
  - name: reynolds-x10-force
    what: "ten times the paper's body force (mg/f = 6e-4) at c = 0.3: ten times U, hence ten times Re and Mach"
    concentration: 0.3
    keys: {body_force: 6.0e-4}
  - name: reynolds-x10-viscosity
    what: "nu / 10 (alpha and beta / 10: nu = (alpha/8 + beta) a_cut v_s) and g / 10 at c = 0.3: the paper's U and Mach, ten times Re"
    concentration: 0.3
    steps: 300000
    keys: {alpha: 0.05, beta: 0.023, body_force: 6.0e-6}
  - name: slow-flow-alpha-g
    what: "alpha / 10 and g / 10 at c = 0.3: nu falls by only 20% (beta dominates it), so U falls ~8x and Re ~6x: a slow flow (shear-rate dependence of the SPH suspension)"
    concentration: 0.3
    steps: 300000
    keys: {alpha: 0.05, body_force: 6.0e-6}
