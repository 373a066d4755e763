# The production PD table at the resolution this 2-core machine allows within reason:
# N = 1e4 (100 x 100; R = L/20 = 4.9 a), c = 0, 0.05, ..., 0.6, five placements per c.
# Steps: scaled with N from the paper's 2e6 at N0 = 4e4 (eq. 8 keeps size, density, sound
# speed and Re; the viscous time in steps grows like N), so every run covers the same number
# of viscous relaxation times as the paper's.
#
# Cost (measured PD throughput 5.6e6 particle-steps/s per core at N = 1e4, tables/README.md):
#   1e4 x 5e5 / 5.6e6 = 890 s = 0.25 CPU-hours per run; 65 runs = 16 CPU-hours
#   = about 8 hours on 2 free cores. Resumable: stop it any time, start it again.
#   suspension campaign tables/scenes/production-pd.yaml      -> tables/production-pd.*
name: production-pd
methods: [pd]
fluid_particles: 10000
realizations: 5
steps: 500000
threads_per_run: 1
checkpoint_interval: 300
output_directory: ..
