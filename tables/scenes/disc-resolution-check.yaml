# Does PD give mu_r > 1 at c = 0.2 once the discs are resolved? At N = 2500 (R = L/20 =
# 2.4 a) PD gives mu_r(0.2) = 0.65-0.76 < 1 (tables/README.md). This checks the production
# resolution N = 1e4 (R = 4.9 a), the paper's geometry and parameters, before the production
# campaign spends its CPU-hours. 1.6e5 steps = the demo's run length in relaxation times
# (steps ~ N). Two runs, about 5 CPU-minutes each.
#   suspension campaign tables/scenes/disc-resolution-check.yaml   -> tables/disc-resolution-check.txt
name: disc-resolution-check
methods: [pd]
fluid_particles: 10000
steps: 160000
threads_per_run: 1
checkpoint_interval: 120
output_directory: ..
cases:
  - name: c0.2-N1e4
    what: "c = 0.2, R = L/20 = 4.9 a, paper parameters"
    concentration: 0.2
