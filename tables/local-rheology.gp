set terminal pngcairo size 900,600
set output 'local-rheology.png'
set datafile separator ','
set xlabel 'local area fraction {/Symbol f}(y) of the discs (R_h)'
set ylabel '{/Symbol m}_{loc}/{/Symbol m}_0 = {/Symbol t}/(du/dy)/{/Symbol m}_0'
set key left top
set grid
plot 'local-rheology.csv' skip 3 using 4:5 with points pt 7 ps 0.4 lc rgb '#9999cc' title 'per run and height', \
     'local-rheology-binned.csv' skip 3 using 5:6:7 with yerrorbars pt 5 ps 1.2 lc rgb '#cc0000' title 'mean per {/Symbol f} bin', \
     1 + 2*x with lines lc rgb '#333333' dt 2 title '2D Einstein 1 + 2{/Symbol f}'
