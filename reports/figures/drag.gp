# Sliding work of a dragged disc against mu N s.
set datafile separator ','
set xlabel "slider displacement [m]"
set ylabel "sliding work W [J]"
set key outside below center horizontal maxcols 2
plot datadir.'/drag.csv' using 1:2 with points lt 1 pt 7 title "dem2d W_i", \
     datadir.'/drag.csv' using 1:3 with lines lt 2 title "{/Symbol m} N s"
