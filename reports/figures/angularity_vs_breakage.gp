# Breakage rate of each cluster type against its Lees angularity (paper section IV.E, Figure 9):
# ours (rounded outline, solver/clusters/angularity.hpp) and the paper's values.
set datafile separator ','
set xlabel "Lees' degree of angularity"
set ylabel "breakage rate (B - 1) / W  [m^2/J]"
set key outside below center horizontal maxcols 2
set offsets 30, 30, graph 0.1, graph 0.1
set format y "%.2e"
plot datadir.'/angularity_breakage.csv' using 2:4 with points lt 1 pt 7 ps 1.5 title "dem2d angularity", \
     '' using 2:4:1 with labels offset 1.5,0.8 notitle, \
     '' using 3:4 with points lt 2 pt 4 ps 1.5 title "the paper's angularity", \
     '' using 3:4:1 with labels offset 1.5,-0.8 notitle
