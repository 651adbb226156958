# Interface shear montage in the style of the paper's Figures 5-8 (validation/shear/shear_report.py
# writes the data): one colour per grain type, loose dashed, dense solid. Top: the shear force with
# the shear stress tau = force / (width x thickness) on the right axis (kPa_per_N.txt: 1e-3 / area),
# the stress ratio tau/sigma_n, and the dilation (constant stress) or the normal force with sigma_n
# on the right axis (constant volume); bottom: the layer profiles and the key, in a panel of its own
# so that it hides no data.
set datafile separator ','
series = system("cat ".datadir."/series.txt")
mode = system("cat ".datadir."/mode.txt")
kPa_per_N = real(system("cat ".datadir."/kPa_per_N.txt"))
colour(s) = grain(s) eq "Single" ? 8 : grain(s) eq "C3" ? 1 : grain(s) eq "C4" ? 3 : grain(s) eq "C5A" ? 2 : 5
# the largest value of column c over the series, for the step of the stress axis
cmax = 0
do for [s in series] { stats datadir.'/'.s.'.csv' using 2 nooutput; if (STATS_max > cmax) { cmax = STATS_max } }
fmax = cmax
cmax = 0
do for [s in series] { stats datadir.'/'.s.'.csv' using 3 nooutput; if (STATS_max > cmax) { cmax = STATS_max } }
nmax = cmax
# the range of the layers' mean rotation: its tics at a round step, about 4 of them (a narrow panel)
rlo = 0; rhi = 0
do for [s in series] { stats datadir.'/'.s.'_layers.csv' using 3 nooutput; rlo = STATS_min < rlo ? STATS_min : rlo; rhi = STATS_max > rhi ? STATS_max : rhi }
set tics font ",8"
set xlabel font ",9" offset 0,0.5
set ylabel font ",9" offset 1.5,0
set title font ",9" offset 0,-0.5
set multiplot layout 2,3 margins 0.07,0.93,0.10,0.95 spacing 0.135,0.14
unset key
set xlabel "shear displacement [mm]"
set ylabel "shear force [N]"
set title "right axis: shear stress {/Symbol t} [kPa]"
set link y2 via y*kPa_per_N inverse y/kPa_per_N
set ytics nomirror
set y2tics nice(fmax * kPa_per_N / 3) font ",8" format "%g"
plot for [s in series] datadir.'/'.s.'.csv' using ($1*1e3):2 with lines lc colour(s) dt 2-dense(s) notitle
unset link y2
unset y2tics
set ylabel "{/Symbol t}/{/Symbol s}_n"
set title "stress ratio (shear / normal force on the surface)"
plot for [s in series] datadir.'/'.s.'.csv' using ($1*1e3):5 with lines lc colour(s) dt 2-dense(s) notitle
third = (mode eq "cs") ? 1e3 : 1
set ylabel ((mode eq "cs") ? "dilation of the top [mm]" : "normal force on the surface [N]")
set title ""
if (mode eq "cv") {
    set title "right axis: normal stress {/Symbol s}_n [kPa]"
    set link y2 via y*kPa_per_N inverse y/kPa_per_N
    set y2tics nice(nmax * kPa_per_N / 3) font ",8" format "%g"
}
plot for [s in series] datadir.'/'.s.'.csv' using ($1*1e3):($3*third) with lines lc colour(s) dt 2-dense(s) notitle
unset link y2
unset y2tics
set title ""
set xlabel "mean x-displacement in the layer [mm]"
set ylabel "layer height [mm]"
plot for [s in series] datadir.'/'.s.'_layers.csv' using ($2*1e3):($1*1e3) with linespoints lc colour(s) dt 2-dense(s) pt 7 ps 0.5 notitle
set xlabel "mean rotation in the layer [rad]"
set xtics ticstep(rlo, rhi, 4)
plot for [s in series] datadir.'/'.s.'_layers.csv' using 3:($1*1e3) with linespoints lc colour(s) dt 2-dense(s) pt 7 ps 0.5 notitle
# the key panel: no axes, the series drawn outside the range so that only their key entries show
unset xlabel
unset ylabel
unset grid
unset border
unset tics
set xrange [0:1]
set yrange [0:1]
set key center center font ",10" samplen 3 spacing 1.0 noopaque nobox
plot for [s in series] 2 with lines lc colour(s) dt 2-dense(s) title s noenhanced
unset multiplot
