# issue 16: Jeffery's rate at production size. One free disc (c = pi R^2/L^2, R = L/20) in the
# no-slip SPH channel at N = 1e4 with the body force of (8), 7.5e4 steps (the SPH production's
# steps); seed 7 is the first whose random placement puts the disc between 0.2 L and 0.32 L
# from a wall (the rule of tests/sph/test_no_slip_disc.cpp: a shear rate of 36-60 % of the
# wall's). The disc's angle comes from the snapshots (/particles/discs/angle), the shear rate
# at its height from the steady profile (/profile/vx); omega / (-u'(y_c)/2) should be 1 within
# 5 %. Analysis: /usr/bin/python3 tests/sph/verification/jeffery_rate.py OUT.h5 OUT.h5md
#   nice -n 19 suspension run tables/scenes/sph-no-slip-jeffery-N10000.yaml -o OUT.h5
method: sph
fluid_particles: 10000
concentration: 0.007853981633974483
placement: random
solid_boundary: no-slip
steps: 75000
seed: 7
threads: 1
checkpoint_interval: 300
snapshots: {interval: 500}
