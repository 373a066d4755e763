# Issue 12, the disc-wall question (tables/README.md "Session 10", "Session 11"): at c = 0.1 the
# production's placements differ by up to 57 %, the highest with 3 of 13 discs at a wall. Are the discs
# held at the walls by the attraction of eq. (6) between disc members and wall particles? The same three
# placements as the production's r1-r3 (seeds from c and r), the same steps and acceptance, under
# disc_wall: paper, with an H5MD snapshot every 5000 steps (77 model time units, ~0.2 tau_int) for the
# discs' distance from the walls and their velocity against the fluid's (tables/scripts/disc_wall.py).
#   nice -n 19 suspension campaign tables/scenes/disc-wall-paper-c0.1.yaml     -> tables/disc-wall-paper-c0.1.*
name: disc-wall-paper-c0.1
methods: [pd]
fluid_particles: 10000
concentrations: [0.1]
realizations: 3
steps: 150000
max_steps: 900000
threads_per_run: 1
checkpoint_interval: 300
base:
  sample_interval: 100
  profile_interval: 10
  placement: packed
  disc_wall: paper
  snapshots: {interval: 5000}
output_directory: ..
fit:
  bootstrap_samples: 200
  closure_from: pd
