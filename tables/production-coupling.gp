# Fig. 3 with the two SPH disc-fluid couplings: PD and SPH of the production campaign
# (production.csv: force (6) in full between ring and fluid particles, the paper's model)
# and the SPH campaign with the repulsive branch of (6) only (production-sph-repulsive.csv,
# disc_fluid: {cutoff: 1}; the same placements). mu_r = mu_s/mu0 by eq. (5), bars: std
# over placements. Run in tables/:   gnuplot production-coupling.gp  -> production-coupling.png
set terminal pngcairo size 900,600 enhanced font 'DejaVu Sans,11'
set output 'production-coupling.png.tmp'
set datafile separator ','
set logscale y
set xrange [-0.01:0.63]
set yrange [0.9:300]
set xlabel 'proppant concentration c'
set ylabel 'mu_s / mu_s(0)'
set title 'Relative viscosity at N = 10^4: PD, and SPH with the disc-fluid force (6) in full and repulsive only' font ',10'
set key top left box opaque
set grid
is(m) = strcol(2) eq m
plot 'production.csv' using 1:(is('pd') ? $10 : NaN):11 with yerrorbars pt 7 ps 1.2 lc rgb '#1f4e99' title 'PD', \
     'production.csv' using ($1+0.004):(is('sph') ? $10 : NaN):11 with yerrorbars pt 5 ps 1.1 lc rgb '#b2182b' title 'SPH, (6) in full (the paper)', \
     'production-sph-repulsive.csv' using ($1+0.008):(is('sph') ? $10 : NaN):11 with yerrorbars pt 9 ps 1.3 lc rgb '#e08214' title 'SPH, repulsive branch of (6) only', \
     [0:0.62] (1 - x/0.77)**-2 with lines dt 3 lw 1.5 lc rgb '#555555' title 'the paper: Maron-Pierce, c* = 0.77', \
     [0:0.62] 1 + 2*x with lines lw 1.5 lc rgb 'black' title 'Einstein 2D, 1 + 2c'
set output
system('mv production-coupling.png.tmp production-coupling.png')
