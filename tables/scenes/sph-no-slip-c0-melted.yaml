# Issue 16, why SPH's mu_r lies above PD's at c = 0.15-0.25 (tables/README.md "Session 11"): is a disordered SPH
# fluid more viscous than the layered one of the pure channel at the campaign's shear rate? The pure fluid of
# sph-no-slip-c0.yaml (N = 1e4, the production's steps and body force), started from a melted lattice
# (random initial velocities 0.3 v_s instead of 0.01: libsuspension/src/methods/sph/README.md "Disordered
# states"), so that v_av(t) shows the viscosity of the disordered state and, if the shear re-orders it, the
# way back to the layered value (mu0 = 0.9849 = 0.916 mu_model).
#   nice -n 19 suspension run tables/scenes/sph-no-slip-c0-melted.yaml -o OUT.h5
method: sph
fluid_particles: 10000
concentration: 0
steps: 75000
seed: 1
threads: 1
checkpoint_interval: 120
wall_clearance: 0.5
solid_boundary: no-slip
random_velocity: 0.3
