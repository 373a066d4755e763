# issue 16: one disc held at the channel centre (fixed_discs: true) in the no-slip SPH channel,
# N = 2500, the paper's R/L = 1/20 (blockage R/(L/2) = 0.1), the body force of (8); ~6 viscous
# times L^2/(pi^2 nu) of flow from the pure fluid's Poiseuille profile. The drag is the mean of
# /checkpoint/simulation/fixed_discs/force_x over the steady window (libsuspension/src/methods/sph/README.md
# "Fixed discs"; tables/README.md "SPH no-slip checks").
#   nice -n 19 suspension run tables/scenes/sph-fixed-disc-N2500.yaml -o OUT.h5
method: sph
fluid_particles: 2500
concentration: 0.007853981633974483   # pi R^2 / L^2: one disc
placement: lattice                    # one disc: the centre (L/2, L/2)
solid_boundary: no-slip
fixed_discs: true
steps: 30000
seed: 1
threads: 1
checkpoint_interval: 300
