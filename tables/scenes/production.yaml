# The production table of issue 6: PD and SPH at the same resolution as production-pd.yaml
# (N = 1e4, steps scaled from the paper's 2e6 at N0 = 4e4 by N/N0), c = 0 ... 0.6, five
# placements per c. The PD runs are exactly those of production-pd (same seeds and scenes):
# copying tables/production-pd.runs/pd-* into tables/production.runs/ reuses them.
#
# Cost: PD 16 CPU-hours (tables/README.md); SPH at most 3 x that (issue 5's throughput goal),
# <= 48 CPU-hours; about 32 hours on 2 free cores in all.
name: production
methods: [pd, sph]
fluid_particles: 10000
realizations: 5
steps: 500000
threads_per_run: 1
checkpoint_interval: 300
output_directory: ..
