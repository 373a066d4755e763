# Two-resolution check of eq. (8) (issue 3, "Verified"): the pure PD fluid at N = 22500
# (150 x 150), steps scaled with N from the production's 1.5e5 at N = 1e4 (the viscous
# relaxation time in steps grows as N): 1.5e5 x 2.25 = 3.375e5 steps, ~10 CPU-minutes.
# Compared with the production's c = 0 runs at N = 1e4 (tables/production.runs/pd-c0.000-r*.h5)
# and the error-vs-time runs at N = 2500, 4900: tables/resolution-check-pd.txt.
#   nice -n 5 suspension run tables/scenes/resolution-check-pd-N22500.yaml -o /work/evt-runs/resolution-check-pd-N22500.h5
method: pd
fluid_particles: 22500
concentration: 0
steps: 337500
seed: 31
threads: 1
checkpoint_interval: 120
