# Issue 12 (resolution), session 11: PD at N = 2500 (50 x 50, R = 2.45 a), c = 0.15 and 0.3, three placements,
# with the production's disc-wall law from session 11 (disc_wall: repulsive), so that with methods-N4900 (PD part)
# and the production (1e4) the resolution series is of one law; methods-N2500.yaml is the same comparison with the
# paper's law (and SPH). Steps: the production's 1.5e5 x N/1e4 = 0.25, continued up to 4.5e5 (N = 2500 reached 20 tau_int of the pure fluid only at 2.45e5 in methods-N2500);
# sampling every 50 steps (1.5 model time: dt grows as N^(-1/2)).
#   nice -n 19 suspension campaign tables/scenes/resolution-pd-N2500.yaml     -> tables/resolution-pd-N2500.*
name: resolution-pd-N2500
methods: [pd]
fluid_particles: 2500
concentrations: [0.15, 0.3]
realizations: 3
steps: 37500
max_steps: 450000
threads_per_run: 1
checkpoint_interval: 300
base:
  sample_interval: 50
  placement: packed
per_method:
  pd: {profile_interval: 5, disc_wall: repulsive}   # the production's law from session 11
output_directory: ..
fit:
  bootstrap_samples: 200
  max_concentration: 0.5
