# Example figure for reports/example (used by tests/report): value against time.
# Reads datadir/xy.csv: header line "# t_s,value", then comma-separated rows.
# Terminal and output are set by preamble.gp -- do not set them here.
set datafile separator ','
set title "Example: damped oscillation, measured against the closed form"
set xlabel "time t [s]"
set ylabel "value [-]"
set xrange [0:3]
set samples 300
reference(t) = exp(-t) * cos(2 * pi * t)
plot datadir.'/xy.csv' using 1:2 with linespoints lt 1 title "measured (example data)", \
     reference(x) with lines lt 2 title "reference: e^{-t} cos(2{/Symbol p}t)"
