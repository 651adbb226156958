# Interface shear montage (paper Figures 5-8) with the band over the sample seeds
# (validation/study/study_report.py writes <role>_shear.csv, <role>_third.csv: x, mean, min, max;
# <role>_layers.csv: layer height, dx mean/min/max, rotation mean/min/max).
set datafile separator ','
series = system("cat ".datadir."/series.txt")
mode = system("cat ".datadir."/mode.txt")
colour(s) = grain(s) eq "C3" ? 1 : grain(s) eq "C4" ? 3 : grain(s) eq "C5A" ? 2 : 5
set style fill transparent solid 0.2 noborder
# the range of the layers' rotation bands: its tics at a round step, about 5 of them
rlo = 0; rhi = 0
do for [s in series] { stats datadir.'/'.s.'_layers.csv' using 6:7 nooutput; rlo = STATS_min_x < rlo ? STATS_min_x : rlo; rhi = STATS_max_y > rhi ? STATS_max_y : rhi }
# fixed margins: the key sits in the bottom strip, outside every panel, which all keep one size
set multiplot layout 2,2 margins 0.09,0.98,0.17,0.98 spacing 0.1,0.13
set key at screen 0.5, screen 0.005 center bottom vertical maxrows 2 font ",8" samplen 2 width 1
set xlabel "shear displacement [mm]"
set ylabel "shear force [N]"
plot for [s in series] datadir.'/'.s.'_shear.csv' using 1:3:4 with filledcurves lc colour(s) notitle, \
     for [s in series] datadir.'/'.s.'_shear.csv' using 1:2 with lines lc colour(s) dt 2-dense(s) title s noenhanced
set ylabel ((mode eq "cs") ? "dilation of the top [mm]" : "normal force on the surface [N]")
set key off
plot for [s in series] datadir.'/'.s.'_third.csv' using 1:3:4 with filledcurves lc colour(s) notitle, \
     for [s in series] datadir.'/'.s.'_third.csv' using 1:2 with lines lc colour(s) dt 2-dense(s) notitle
set xlabel "mean horizontal displacement in the layer [mm]"
set ylabel "layer height [mm]"
plot for [s in series] datadir.'/'.s.'_layers.csv' using 2:1:3:4 with xerrorlines lc colour(s) dt 2-dense(s) pt 7 ps 0.5 notitle
set xlabel "mean rotation in the layer [rad]"
set xtics ticstep(rlo, rhi, 5)
plot for [s in series] datadir.'/'.s.'_layers.csv' using 5:1:6:7 with xerrorlines lc colour(s) dt 2-dense(s) pt 7 ps 0.5 notitle
unset multiplot
