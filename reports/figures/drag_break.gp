# Sliding work of the apex disc of a dragged C3 against the slider displacement, with W0 V thresholds.
set datafile separator ','
set xlabel "slider displacement [m]"
set ylabel "sliding work of the apex disc [J]"
set key outside below center horizontal maxcols 2
plot datadir.'/drag_break.csv' using ($4==1 ? $1 : 1/0):2 with lines lt 1 lw 2 title "size scale 1: W_3", \
     datadir.'/drag_break.csv' using ($4==1 ? $1 : 1/0):3 with lines lt 2 title "size scale 1: W_0 V_3", \
     datadir.'/drag_break.csv' using ($4==2 ? $1 : 1/0):2 with lines lt 3 lw 2 title "size scale 2: W_3", \
     datadir.'/drag_break.csv' using ($4==2 ? $1 : 1/0):3 with lines lt 4 dt 2 title "size scale 2: W_0 V_3"
