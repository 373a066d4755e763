# Issue 12, the disc-wall question (tables/README.md "Session 11"): the production's c = 0.1 placement r1
# (production.yaml: seed 1 + (r - 1) + 100 round(1000 c)), run under disc_wall: repulsive for 6e5 steps (the
# production's c = 0.1 runs stopped at 6.0e5, 9e5 and 6.6e5), with an H5MD snapshot every 5000 steps
# (77 model time units) for the discs' distance from the walls and their lag behind the fluid
# (tables/scripts/disc_wall.py). disc_wall: paper is the production's law: its trajectory is the
# production run's, bit for bit (snapshots are passive).
#   nice -n 19 suspension run tables/scenes/disc-wall-c0.1-r1-repulsive.yaml -o OUT.h5
method: pd
fluid_particles: 10000
concentration: 0.1
seed: 10001
steps: 600000
threads: 1
checkpoint_interval: 300
plots: false
sample_interval: 100
profile_interval: 10
placement: packed
disc_wall: repulsive
snapshots: {interval: 5000}
