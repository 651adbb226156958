# Where and when discs broke (validation/shear/break_map.py writes the data): one column per grain type
# of the dense damage runs of one boundary condition. Top: the bed at the end (every disc grey) and
# each break at the position of its disc when it broke, coloured by the shear displacement then;
# bottom: the height of each break against the shear displacement. The sawtooth is at y = 0.
set datafile separator ','
grains = system("cat ".datadir."/series.txt")
n = words(grains)
width = real(system("cat ".datadir."/width_m.txt")) * 1e3
shear = real(system("cat ".datadir."/shear_m.txt")) * 1e3
# the bed's height: the highest disc top of the final states, or a break above it
ytop = 0
do for [g in grains] { stats datadir.'/'.g.'_discs.csv' using (($2 + $3) * 1e3) nooutput; ytop = STATS_max > ytop ? STATS_max : ytop }
count(g) = int(system("grep -vc '^#' ".datadir."/".g."_breaks.csv"))
do for [g in grains] { if (count(g) > 0) { stats datadir.'/'.g.'_breaks.csv' using ($2 * 1e3) nooutput; ytop = STATS_max > ytop ? STATS_max : ytop } }
set tics font ",8"
set xlabel font ",9" offset 0,0.5
set ylabel font ",9" offset 1,0
set title font ",10" offset 0,-0.6
set palette defined (0 "#0072B2", 0.5 "#E69F00", 1 "#D55E00")
set cbrange [0:shear]
unset colorbox
set multiplot layout 2,n margins 0.08,0.88,0.1,0.94 spacing 0.04,0.12
unset key
do for [i = 1:n] {
    g = word(grains, i)
    set title g." (".count(g)." breaks)" noenhanced
    set size ratio -1
    set xrange [0:width]
    set yrange [0:ytop]
    set xtics ticstep(0, width, 3)
    set ytics ticstep(0, ytop, 4)
    set xlabel "x [mm]"
    set ylabel (i == 1 ? "y [mm]" : "")
    set format y (i == 1 ? "%g" : "")
    if (i == n) { set colorbox user origin screen 0.9, screen 0.55 size screen 0.015, screen 0.36; set cblabel "shear displacement at the break [mm]" font ",8" }
    plot datadir.'/'.g.'_discs.csv' using ($1*1e3):($2*1e3):($3*1e3) with circles lc rgb "#b0b0b0" fs solid 0.35 noborder notitle, \
         datadir.'/'.g.'_breaks.csv' using ($1*1e3):($2*1e3):($3*1e3) with points pt 7 ps 0.7 lc palette notitle
    unset colorbox
}
set size noratio
do for [i = 1:n] {
    g = word(grains, i)
    set title ""
    set xrange [0:shear]
    set yrange [0:ytop]
    set xtics ticstep(0, shear, 3)
    set ytics ticstep(0, ytop, 4)
    set xlabel "shear displacement [mm]"
    set ylabel (i == 1 ? "height of the break [mm]" : "")
    set format y (i == 1 ? "%g" : "")
    plot datadir.'/'.g.'_breaks.csv' using ($3*1e3):($2*1e3):($3*1e3) with points pt 7 ps 0.6 lc palette notitle
}
unset multiplot
