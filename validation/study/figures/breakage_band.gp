# Breakage factor vs sliding work per unit area with the band over the sample seeds, as small
# multiples: one column per grain type; top row B, bottom row B - 1 on a log axis, where a run that
# breaks only a few discs (constant stress) shows instead of lying flat on B = 1. Colour: constant
# stress (blue) or constant volume (vermillion); solid: dense, dashed: loose; shaded: the lowest to the
# highest seed. Data (validation/study/study_figures.py): <role>.csv = W [J/m^2], B mean, B min, B max.
set datafile separator ','
series = system("cat ".datadir."/series.txt")
grains = grains_of(series)
n = words(grains)
# common ranges over every series (before any range is set: stats obeys them)
wmax = 0; bmax = 1; bpos = 1e9
do for [s in series] {
    stats datadir.'/'.s.'.csv' using ($1/1e3):2 nooutput
    wmax = STATS_max_x > wmax ? STATS_max_x : wmax
    bmax = STATS_max_y > bmax ? STATS_max_y : bmax
    stats datadir.'/'.s.'.csv' using ($1/1e3):4 nooutput
    bmax = STATS_max_y > bmax ? STATS_max_y : bmax
    stats datadir.'/'.s.'.csv' using ($2 > 1 ? $2 - 1 : 1e9) nooutput
    bpos = STATS_min < bpos ? STATS_min : bpos
}
rows = bpos < 1e9 ? 2 : 1
span = bmax > 1 ? bmax - 1 : 0.01
set style fill transparent solid 0.2 noborder
set tics font ",8"
set xlabel font ",9" offset 0,0.5
set ylabel font ",9" offset 1,0
set title font ",10" offset 0,-0.6
set xrange [0:wmax * 1.02]
set xtics ticstep(0, wmax, 3)
set multiplot layout rows,n margins 0.08,0.98,(rows == 2 ? 0.17 : 0.24),0.95 spacing 0.05,0.1
unset key
do for [i = 1:n] {
    g = word(grains, i)
    set title g noenhanced
    set ylabel (i == 1 ? "breakage factor B (paper D_{50})" : "")
    set format y (i == 1 ? "%g" : "")
    set yrange [1 - 0.03 * span : 1 + 1.08 * span]
    set ytics ticstep(0, span, 4)
    set xlabel (rows == 1 ? "sliding work per area [kJ/m^2]" : "")
    plot for [s in of_grain(series, g)] datadir.'/'.s.'.csv' using ($1/1e3):3:4 with filledcurves lc 2-cs(s) notitle, \
         for [s in of_grain(series, g)] datadir.'/'.s.'.csv' using ($1/1e3):2 with lines lc 2-cs(s) dt 2-dense(s) notitle
}
if (rows == 2) {
    set logscale y
    set yrange [bpos / 2 : span * 2]
    set ytics autofreq
    set format y "10^{%T}"
    set mytics 10
    do for [i = 1:n] {
        g = word(grains, i)
        set title ""
        set ylabel (i == 1 ? "B - 1 (log)" : "")
        set format y (i == 1 ? "10^{%T}" : "")
        set xlabel "sliding work per area [kJ/m^2]"
        plot for [s in of_grain(series, g)] datadir.'/'.s.'.csv' using ($1/1e3):($3 > 1 ? $3 - 1 : bpos / 2):($4 > 1 ? $4 - 1 : bpos / 2) \
                 with filledcurves lc 2-cs(s) notitle, \
             for [s in of_grain(series, g)] datadir.'/'.s.'.csv' using ($1/1e3):($2 > 1 ? $2 - 1 : NaN) with lines lc 2-cs(s) dt 2-dense(s) notitle
    }
    unset logscale y
}
# the key: a strip of its own below the panels, four entries
set origin 0, 0
set size 1, 0.06
set lmargin 0; set rmargin 0; set tmargin 0; set bmargin 0
unset border; unset tics; unset xlabel; unset ylabel; unset title
set xrange [0:1]; set yrange [0:1]
set key center center horizontal maxrows 1 maxcols 4 font ",9" samplen 3 noopaque nobox
plot 2 with lines lc 1 dt 1 title "constant stress, dense", 2 with lines lc 1 dt 2 title "constant stress, loose", \
     2 with lines lc 2 dt 1 title "constant volume, dense", 2 with lines lc 2 dt 2 title "constant volume, loose"
unset multiplot
