# Issue 12 (resolution) and issue 16 (PD against SPH), session 11: the methods-N2500 comparison at
# N = 4900 (70 x 70, R = 3.4 a), so that with N = 2500 and the production's 1e4 each method has three
# resolutions at c = 0.15 and 0.3 (tables/README.md "Session 11": PD's mu_r(0.3) is 1.85 at N = 2500
# and 3.07 at 1e4). Steps: the production's (PD 1.5e5, SPH 7.5e4 at 1e4) x N/1e4 = 0.49, as
# production-N40000.yaml scales them (x 4 at 4e4), continued up to 4.4e5 (production's 9e5 x 0.49);
# sampling every 70 steps (1.5 model time in PD: dt grows as N^(-1/2)).
#   nice -n 19 suspension campaign tables/scenes/methods-N4900.yaml     -> tables/methods-N4900.*
name: methods-N4900
methods: [pd, sph]
fluid_particles: 4900
concentrations: [0.15, 0.3]
realizations: 3
steps: 73500
steps_per_method: {sph: 36750}
max_steps: 441000
threads_per_run: 1
checkpoint_interval: 300
base:
  sample_interval: 70
  placement: packed
per_method:
  pd: {profile_interval: 7, disc_wall: repulsive}   # the production's law from session 11
  sph: {wall_clearance: 0.5, solid_boundary: no-slip}
output_directory: ..
fit:
  bootstrap_samples: 200
  max_concentration: 0.5
