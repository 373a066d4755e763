# tables/disc-wall-c0.1.png from tables/disc-wall-c0.1-frames.csv (tables/scripts/disc_wall.py):
#   gnuplot -e "csv='tables/disc-wall-c0.1-frames.csv'; png='tables/disc-wall-c0.1.png'" tables/scripts/disc_wall.gp
# Every disc's height across the channel over the steady window of placement r1 (c = 0.1, N = 1e4), under the
# paper's disc-wall law and the repulsive one: the paper's law keeps two discs at the lower wall.
set terminal pngcairo size 1000,800 enhanced font 'DejaVu Sans,11'
set output png
set datafile separator ','
set multiplot layout 2,1 title "PD, c = 0.1, N = 10^4, placement r1: the 13 disc centres across the channel (walls at 0 and 100 a)"
set ylabel 'y_c (a)'
set yrange [0:100]
set xrange [0:*]
set key off
set grid
sel(run, d, col) = (strcol(1) eq run && column(3) == d) ? column(col) : 1/0
ya(run, d) = sel(run, d, 4)
set title "disc\\_wall: paper (the full eq. (6) between disc members and wall rows): mu_s = 1.160 +- 0.016"
set arrow 1 from graph 0, first 5.9 to graph 1, first 5.9 nohead dt 3 lc rgb 'gray50'
set arrow 2 from graph 0, first 94.1 to graph 1, first 94.1 nohead dt 3 lc rgb 'gray50'
# y in the CSV is in model length; a = L/100 with L = 58.8 model length at N = 1e4 (the production's channel)
a = 0.588
plot for [d=0:12] csv using 2:(sel('disc-wall-c0.1-r1-paper', d, 4) / a) with points pt 7 ps 0.35
set title "disc\\_wall: repulsive (the disc-disc law: the repulsive branch only): mu_s = 0.913 +- 0.010"
set xlabel 'time (model units)'
plot for [d=0:12] csv using 2:(sel('disc-wall-c0.1-r1-repulsive', d, 4) / a) with points pt 7 ps 0.35
unset multiplot
