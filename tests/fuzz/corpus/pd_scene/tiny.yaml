method: pd
fluid_particles: 2500
concentration: 0.1
steps: 1500
sample_interval: 10
profile_bins: 20
threads: 1
seed: 11
checkpoint_interval: 0.05
snapshots: {interval: 100, file: s.h5md}
reference: {particles: 40000, mass: 0.09, distance: 0.3, force: 0.3}
thermostat: {enabled: true, strip_width: 2, time_constant: 1, temperature: 0.01}
placement: lattice
