# Error against step size, log-log, with slope-1 and slope-2 guides.
set datafile separator ','
set logscale xy
set format y "10^{%L}"
set xlabel "dt / oscillation period [-]"
set ylabel "error of the overlap / amplitude [-]"
set key outside below center horizontal maxcols 2
plot datadir.'/convergence.csv' using 1:2 with linespoints lt 1 pt 7 title "undamped", \
     datadir.'/convergence.csv' using 1:3 with linespoints lt 3 pt 5 title "damping ratio 0.1", \
     50*x**2 with lines lt 7 title "slope 2", 0.5*x with lines lt 8 dt 3 title "slope 1"
