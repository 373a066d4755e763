# tables/pd-vs-sph.png from tables/pd-vs-sph.csv (tables/scripts/compare_methods.py):  gnuplot tables/pd-vs-sph.gp
set terminal pngcairo size 900,650 enhanced font 'DejaVu Sans,11'
set output 'tables/pd-vs-sph.png'
csv = 'tables/pd-vs-sph.csv'
set datafile separator ','
set title '{/Symbol m}_r(c) of each set (label: method, law, N), error bars: standard error of the mean over placements'
set xlabel 'c (nominal area fraction, {/Symbol p}R^2 N_p / L^2)'
set ylabel '{/Symbol m}_s / {/Symbol m}_0'
set logscale y
set key top left
set grid
set xrange [-0.02:0.62]
set yrange [0.8:150]
sel(name, col) = (strcol(2) eq name) ? column(col) : 1/0
einstein(x) = x <= 0.25 ? 1 + 2 * x : 1/0  # the 2D dilute limit of a disc, [mu] = 2
plot csv using ($1+-0.004):(sel('PD N = 1e4 (disc-wall law paper)', 5)):(sel('PD N = 1e4 (disc-wall law paper)', 6)) with yerrorlines pt 5 lw 1.5 title 'PD N = 1e4 (disc-wall law paper)', \
     csv using ($1+0.0):(sel('SPH no-slip N = 1e4', 5)):(sel('SPH no-slip N = 1e4', 6)) with yerrorlines pt 7 lw 1.5 title 'SPH no-slip N = 1e4', \
     csv using ($1+0.004):(sel('SPH paper coupling N = 1e4 (issue 6)', 5)):(sel('SPH paper coupling N = 1e4 (issue 6)', 6)) with yerrorlines pt 9 lw 1.5 title 'SPH paper coupling N = 1e4 (issue 6)', \
     einstein(x) with lines dt 2 lc rgb 'gray40' title 'Einstein, 2D, unbounded shear: 1 + 2c'
