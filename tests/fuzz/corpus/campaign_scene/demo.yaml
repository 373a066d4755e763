# suspension demo campaign (embedded; libsuspension/src/campaign/demo.cpp)
# PD, N = 2500, c = 0 ... 0.3, 2 realizations: about 2-3 minutes on 2 cores
name: demo-campaign
methods: [pd]
fluid_particles: 2500
concentrations: [0, 0.1, 0.2, 0.3]
realizations: 2
steps: 50000
threads_per_run: 1
checkpoint_interval: 30
fit:
  bootstrap_samples: 400
