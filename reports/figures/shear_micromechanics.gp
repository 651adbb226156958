# Micromechanics of the dense shear runs of one boundary condition and damage
# (validation/shear/shear_micromechanics.py writes the data): one colour per grain type. Panels
# against the shear displacement: q/p inside (solid) and outside (dashed) the shear zone; the
# mechanical coordination likewise; the shear-zone thickness of each written state; the fabric's
# principal direction and anisotropy; the whole sample's q/p; the key below the panels.
set datafile separator ','
series = system("cat ".datadir."/series.txt")
colour(s) = s eq "Single" ? 8 : s eq "C3" ? 1 : s eq "C4" ? 3 : s eq "C5A" ? 2 : 5
set tics font ",8"
set xlabel font ",9" offset 0,0.5
set ylabel font ",9" offset 1.5,0
set title font ",9" offset 0,-0.5
set multiplot layout 2,3 margins 0.07,0.97,0.16,0.95 spacing 0.09,0.15
unset key
set xrange [0:*]
set xlabel "shear displacement [mm]"
set ylabel "q/p"
set title "q/p in (solid) and out (dashed) of the zone"
plot for [s in series] datadir.'/'.s.'.csv' using ($1*1e3):2 with lines lc colour(s) dt 1 notitle, \
     for [s in series] datadir.'/'.s.'.csv' using ($1*1e3):3 with lines lc colour(s) dt 2 notitle
set ylabel "Z_m"
set title "mechanical coordination, in and out"
plot for [s in series] datadir.'/'.s.'.csv' using ($1*1e3):4 with lines lc colour(s) dt 1 notitle, \
     for [s in series] datadir.'/'.s.'.csv' using ($1*1e3):5 with lines lc colour(s) dt 2 notitle
set ylabel "thickness [mm]"
set title "shear zone (coarse-grained velocity)"
set yrange [0:*]
plot for [s in series] datadir.'/'.s.'_thickness.csv' using ($1*1e3):($2*1e3) with linespoints lc colour(s) pt 7 ps 0.7 notitle
set autoscale y
set ylabel "direction [deg from +x]"
set title "fabric: principal direction"
plot for [s in series] datadir.'/'.s.'.csv' using ($1*1e3):6 with lines lc colour(s) dt 1 notitle
set ylabel "a"
set title "fabric: anisotropy a"
plot for [s in series] datadir.'/'.s.'.csv' using ($1*1e3):7 with lines lc colour(s) dt 1 notitle
set ylabel "q/p"
set title "q/p of the whole sample"
set key at screen 0.5, screen 0.03 center bottom horizontal maxrows 1 font ",10" samplen 3 noopaque nobox
plot for [s in series] datadir.'/'.s.'.csv' using ($1*1e3):8 with lines lc colour(s) dt 1 title s noenhanced
unset multiplot
