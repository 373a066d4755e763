# Error against run time (issues 3 and 5, "Error against run time"): sph at N = 2500, c = 0.3.
# The steady window should hold many integrated autocorrelation times of v_av; those
# measured (tables/error-vs-time-*.txt) are 200-600 model time units at N = 2500, of the
# order of the viscous relaxation time rho L^2/(pi^2 mu) (in steps ~ N, as mu ~ N^-1/2 and
# dt ~ N^-1/2); the steps grow with N, within the session's CPU budget of ~40 CPU-minutes
# for all these runs, which leaves 20-60 tau_int per window (not "many" at N >= 4900).
# Run (1 thread, checkpoints every 120 s, resumable with --resume):
#   nice -n 5 suspension run tables/scenes/error-vs-time-sph-c0.3-N2500.yaml -o /work/evt-runs/error-vs-time-sph-c0.3-N2500.h5
# Report: tables/error-vs-time-sph.txt (suspension report error-vs-time, see there).
method: sph
fluid_particles: 2500
concentration: 0.3
steps: 200000
seed: 22
threads: 1
checkpoint_interval: 120
wall_clearance: 0.5  # as the N = 1e4 production campaign (tables/scenes/production.yaml)
