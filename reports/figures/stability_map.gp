# Stability map (validation/stability/stability_map.cpp): largest stable step, in units of the
# undamped critical step of the same scene, against the damping ratio. Columns of stability_map.csv:
#  1 zeta  2 pair_normal_theory 3 lo 4 hi  5 pair_tangential_theory 6 lo 7 hi
#  8 packing_step_rule 9 packing_lo 10 packing_hi  11 documented_0.1 12 documented_0.2
set datafile separator ','
set logscale y
set yrange [0.01:1.5]
set xrange [-0.03:1.03]
set xlabel "damping ratio {/Symbol z} [-]"
set ylabel "dt / dt_{crit}({/Symbol z} = 0) [-]"
set key outside below center horizontal maxcols 2 font ",9" samplen 2
f = datadir.'/stability_map.csv'
plot f using 1:11:12 with filledcurves lc rgb "#e0e0e0" title "documented dt\\_fraction 0.1-0.2 x dt_{crit}({/Symbol z})", \
     f using 1:2 with lines lt 2 title "closed form, normal mode", \
     f using 1:5 with lines lt 6 dt (8,4) title "closed form, tangential mode (damped at {/Symbol \326}3 {/Symbol z})", \
     f using 1:(($3+$4)/2):3:4 with yerrorbars lt 1 pt 7 title "bonded pair, kt = kn/10 (measured)", \
     f using 1:(($6+$7)/2):6:7 with yerrorbars lt 3 pt 9 title "bonded pair, kt = kn (measured)", \
     f using 1:(($9+$10)/2):9:10 with yerrorbars lt 4 pt 5 title "36 bonded CMIX clusters, dense (measured)", \
     f using 1:8 with lines lt 7 title "solver's dt_{crit}({/Symbol z}) of the packing"
