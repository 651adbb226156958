# Breakage factor vs sliding work per unit area for W0 = 1e6 .. 1e8 J/m^3 (C5A dense): one column per
# boundary condition (constant stress, constant volume), top row B, bottom row B - 1 on a log axis; one
# colour per W0. The work axis (log) starts where the first disc breaks in any run: below it every
# curve is flat on B = 1. Data (shear_figures.py w0_sweep): <case>.csv = sliding work per area [J/m^2]
# (positive only), B; series.txt = the cases, named <grain>_<state>_<bc>_damage_W0_<W0>.
set datafile separator ','
series = system("cat ".datadir."/series.txt")
w0(s) = s[strstrt(s, "W0_") + 3:strlen(s)]
colour(s) = w0(s) eq "1e6" ? 2 : w0(s) eq "3e6" ? 4 : w0(s) eq "1e7" ? 1 : w0(s) eq "3e7" ? 3 : 5
of_bc(l, b) = (r_ = "", sum [i_ = 1:words(l)] (strstrt(word(l, i_), "_" . b . "_") > 0 ? (r_ = r_ . " " . word(l, i_), 0) : 0), r_)
# ranges over every series: the work where B first leaves 1, the largest work, B and the smallest B - 1 > 0
wbreak = 1e30; wmax = 0; bmax = 1; bpos = 1e9
do for [s in series] {
    stats datadir.'/'.s.'.csv' using ($2 > 1 ? $1/1e3 : 1e30) nooutput
    wbreak = STATS_min < wbreak ? STATS_min : wbreak
    stats datadir.'/'.s.'.csv' using ($1/1e3):2 nooutput
    wmax = STATS_max_x > wmax ? STATS_max_x : wmax
    bmax = STATS_max_y > bmax ? STATS_max_y : bmax
    stats datadir.'/'.s.'.csv' using ($2 > 1 ? $2 - 1 : 1e9) nooutput
    bpos = STATS_min < bpos ? STATS_min : bpos
}
wlow = wbreak < 1e30 ? wbreak / 2 : wmax / 100
span = bmax > 1 ? bmax - 1 : 0.01
rows = bpos < 1e9 ? 2 : 1
bcs = "cs cv"
bcname(b) = b eq "cs" ? "constant stress" : "constant volume"
set tics font ",8"
set xlabel font ",9" offset 0,0.5
set ylabel font ",9" offset 1,0
set title font ",10" offset 0,-0.6
set logscale x
set xrange [wlow : wmax * 1.2]
set format x "%g"
set xtics (0.01, 0.03, 0.1, 0.3, 1, 3, 10, 30, 100, 300)
set multiplot layout rows,2 margins 0.09,0.98,(rows == 2 ? 0.17 : 0.24),0.95 spacing 0.06,0.1
unset key
do for [i = 1:2] {
    b = word(bcs, i)
    set title bcname(b)
    set ylabel (i == 1 ? "breakage factor B (paper D_{50})" : "")
    set format y (i == 1 ? "%g" : "")
    set yrange [1 - 0.03 * span : 1 + 1.08 * span]
    set ytics ticstep(0, span, 4)
    set xlabel (rows == 1 ? "sliding work per area [kJ/m^2] (log)" : "")
    plot for [s in of_bc(series, b)] datadir.'/'.s.'.csv' using ($1/1e3):2 with lines lc colour(s) dt 1 notitle
}
if (rows == 2) {
    set logscale y
    set yrange [bpos / 2 : span * 2]
    set ytics autofreq
    set mytics 10
    do for [i = 1:2] {
        b = word(bcs, i)
        set title ""
        set ylabel (i == 1 ? "B - 1 (log)" : "")
        set format y (i == 1 ? "10^{%T}" : "")
        set xlabel "sliding work per area [kJ/m^2] (log)"
        plot for [s in of_bc(series, b)] datadir.'/'.s.'.csv' using ($1/1e3):($2 > 1 ? $2 - 1 : NaN) with lines lc colour(s) dt 1 notitle
    }
    unset logscale y
}
# the key: the W0 of each colour, a strip below the panels
unset logscale x
set origin 0, 0
set size 1, 0.06
set lmargin 0; set rmargin 0; set tmargin 0; set bmargin 0
unset border; unset tics; unset xlabel; unset ylabel; unset title
set xrange [0:1]; set yrange [0:1]
set key center center horizontal maxrows 1 maxcols 6 font ",9" samplen 2 noopaque nobox title "W_0 [J/m^3]:"
plot for [w in "1e6 3e6 1e7 3e7 1e8"] 2 with lines lc colour("W0_".w) dt 1 title w
unset multiplot
