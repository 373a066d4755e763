# The seed paper's full-resolution campaign (§3, §4): N = 4e4 particles, 2e6 steps per run,
# c = 0, 0.05, ..., 0.6, five placements per c, PD and SPH (130 runs; the paper: "approximately
# two weeks work" of a 144-core machine, one core per problem).
#
# Cost, from throughput measured on this project's machine (tables/README.md, "Cost"):
#   PD : 5.5e6 particle-steps per second per core (one thread, CPU time, N = 4e4)
#        -> 4e4 x 2e6 / 5.5e6 = 1.45e4 s = 4.0 CPU-hours per run, 65 runs = 260 CPU-hours
#   SPH: not measured here (issue 5 aims at >= 1/3 of PD's throughput): <= 3 x PD per run,
#        <= 12 CPU-hours per run, <= 790 CPU-hours for 65 runs
#   all: about 1050 CPU-hours: 22 hours on 48 cores, 5.5 days (PD alone) on 2 cores.
#   mpirun -n K suspension campaign tables/scenes/paper-full-resolution.yaml
# Every run checkpoints every 10 minutes; the campaign resumes where it stopped.
name: paper-full-resolution
methods: [pd, sph]
fluid_particles: 40000
realizations: 5
steps: 2000000
threads_per_run: 1
checkpoint_interval: 600
output_directory: ..
fit:
  bootstrap_samples: 2000
