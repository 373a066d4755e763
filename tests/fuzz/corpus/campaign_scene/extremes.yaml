# Extreme cases (issue 6): does the PD channel run to a sane result, or stop with a clear
# message, far from the paper's conditions? Each case is one run plus a pure-fluid reference
# under the same conditions (mu0 for mu_r); see libsuspension/src/campaign/README.md.
# A case may set its own fluid_particles and steps (its reference run uses the same).
#   suspension campaign tables/scenes/extremes.yaml        -> tables/extremes.txt, .csv
name: extremes
methods: [pd]
fluid_particles: 4900        # 70 x 70: R = L/20 = 3.4 a (two rings fit), affordable
steps: 100000                # ~ 2e6 x N/N0: the paper's run length in viscous times (eq. 8)
threads_per_run: 1
checkpoint_interval: 120
output_directory: ..
cases:
  - name: jamming-c0.6
    what: "c = 0.6 near jamming (square lattice of discs, c > 0.4 as in the paper)"
    concentration: 0.6
  - name: jamming-c0.6-N1e4
    what: "c = 0.6 near jamming at N = 1e4 (R = 4.9 a): the 76 discs fit the 9 x 9 lattice with the default gaps; the production's steps"
    concentration: 0.6
    fluid_particles: 10000
    steps: 150000
  - name: density-ratio-10
    what: "rho_p/rho_f = 10 (the paper: 2) at c = 0.3"
    concentration: 0.3
    keys: {density_ratio: 10}
  - name: reynolds-x10
    what: "ten times the paper's body force (mg/f = 2.58e-4): Re ~ 10 x 30 at c = 0.3"
    concentration: 0.3
    keys: {body_force: 2.58e-4}
  - name: jamming-c0.6-tight
    what: "c = 0.6 with smaller placement gaps (0.25 a between discs and from the walls): the 76 discs fit the 9 x 9 lattice at N = 4900"
    concentration: 0.6
    keys: {disc_gap: 0.25, wall_clearance: 0.25}
