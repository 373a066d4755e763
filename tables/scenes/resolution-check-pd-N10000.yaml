# Two-resolution check of eq. (8) (issue 3, "Verified"): a second pure PD fluid run at
# N = 1e4 (100 x 100) beside the production campaign's pd-c0.000-r1 (the campaign's
# further c = 0 realizations come late in its order, after this session), with the
# production's 1.5e5 steps and another seed. Result: tables/resolution-check-pd.txt.
#   nice -n 5 suspension run tables/scenes/resolution-check-pd-N10000.yaml -o /work/evt-runs/resolution-check-pd-N10000.h5
method: pd
fluid_particles: 10000
concentration: 0
steps: 150000
seed: 41
threads: 1
checkpoint_interval: 120
