# Common style of every dem2d report figure.
#
# make_report.py runs, with cwd = REPORT_DIR:
#   gnuplot -e "datadir='...'; outfile='....png'" reports/figures/preamble.gp <figure script>
# so this file runs first and the figure script only plots (it must NOT set the
# terminal or the output).  See reports/figures/README.md.

if (!exists("outfile")) {
    print "preamble.gp: variable 'outfile' is not set (run through reports/make_report.py)"
    exit status 1
}

# pngcairo: antialiased PNG, part of Debian 12's gnuplot-nox (cairo + pango).
# "Sans" is resolved by fontconfig (DejaVu Sans on Debian).  Enhanced text is on, so
# F_n and m^2 typeset as sub/superscripts; write a literal underscore as '\\_' or add
# "noenhanced" to that label.
set terminal pngcairo size 900,600 enhanced font "Sans,12" linewidth 1.2 background rgb "white"
set output outfile

# Reading data: '#' lines are comments (gnuplot's default); CSV scripts add
#   set datafile separator ','
set datafile commentschars "#"

# Frame, grid and key.
set border 3 lc rgb "#404040"
set tics nomirror out
set grid xtics ytics lt 1 lw 0.8 lc rgb "#d8d8d8"
# the key below the plot, outside the data (no box: its edge would cross the x label)
set key outside below center horizontal maxcols 2 noopaque nobox samplen 3 spacing 1.2

# Palette: Okabe-Ito, colour-blind safe.  Convention:
#   lt 1  dem2d result (measured)        blue        solid, filled circles
#   lt 2  reference (closed form/paper)  vermillion  dashed, open squares
#   lt 3..6  further series              green, orange, purple, sky blue
#   lt 7  tolerance band / limits        grey        dotted
#   lt 8  black, solid (annotations)
set linetype 1 lc rgb "#0072B2" lw 2.0 dt 1       pt 7 ps 0.8
set linetype 2 lc rgb "#D55E00" lw 2.0 dt (8,4)   pt 4 ps 0.9
set linetype 3 lc rgb "#009E73" lw 2.0 dt 1       pt 9 ps 0.9
set linetype 4 lc rgb "#E69F00" lw 2.0 dt 1       pt 5 ps 0.8
set linetype 5 lc rgb "#CC79A7" lw 2.0 dt 1       pt 11 ps 0.9
set linetype 6 lc rgb "#56B4E9" lw 2.0 dt 1       pt 13 ps 0.9
set linetype 7 lc rgb "#808080" lw 1.5 dt (2,3)   pt 1 ps 0.8
set linetype 8 lc rgb "#000000" lw 1.5 dt 1       pt 2 ps 0.8
set linetype cycle 8
# The same as line styles, for scripts that prefer "ls N".
do for [i=1:8] { set style line i lt i }

# Helpers of the figure scripts (small multiples, few tics, series names "<grain>_<state>_<bc>_...").
# nice(x): a round step (1, 2 or 5 x 10^n) near x; ticstep(lo, hi, n): the round step giving about n tics
# on [lo, hi], so that tick labels never run into each other in a small panel.
nice(x) = (x <= 0 ? 1 : (m_ = x / 10**floor(log10(x)), 10**floor(log10(x)) * (m_ < 1.5 ? 1 : m_ < 3.5 ? 2 : m_ < 7.5 ? 5 : 10)))
ticstep(lo, hi, n) = nice(abs(hi - lo) / n)
grain(s) = s[1:strstrt(s, "_") - 1]
dense(s) = strstrt(s, "_dense") > 0
cs(s) = strstrt(s, "_cs") > 0
# the words of list `l` (space separated) whose grain is g, and the grains of `l` in order of appearance
of_grain(l, g) = (r_ = "", sum [i_ = 1:words(l)] (grain(word(l, i_)) eq g ? (r_ = r_ . " " . word(l, i_), 0) : 0), r_)
grains_of(l) = (r_ = "", sum [i_ = 1:words(l)] (strstrt(" " . r_ . " ", " " . grain(word(l, i_)) . " ") == 0 ? (r_ = r_ . " " . grain(word(l, i_)), 0) : 0), r_)
