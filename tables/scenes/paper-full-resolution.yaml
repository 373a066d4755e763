# The seed paper's full-resolution campaign (§3, §4): N = 4e4 particles, 2e6 steps per run,
# c = 0, 0.05, ..., 0.6, five placements per c, PD and SPH (130 runs; the paper: "approximately
# two weeks work" of a 144-core machine, one core per problem).
#
# Cost, from throughput measured on this project's machine (one thread per run, N = 4e4,
# particle-steps per wall second on an idle core; libsuspension/src/methods/pd/README.md and
# libsuspension/src/methods/sph/README.md, "Speed"):
#   PD : 1.58e7 (pd_vs_lammps.sh, commit 9e1cc97; LAMMPS 5.7e6 on the same system)
#        -> 4e4 x 2e6 / 1.58e7 = 5.1e3 s = 1.4 CPU-hours per run, 65 runs = 92 CPU-hours
#   SPH: 0.43 of PD at this N (sph_throughput, commit 0b51972) = 6.8e6
#        -> 1.2e4 s = 3.3 CPU-hours per run (2e6 steps, as the paper), 65 runs = 213 CPU-hours
#   all: about 305 CPU-hours: 6.4 hours on 48 cores, 6.4 days on 2 cores. (The paper's two weeks
#   on 144 cores, one core per run, imply ~6.6e4 particle-steps per core-second in 2013.)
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
