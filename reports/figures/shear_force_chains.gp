# Force chains of a shear case (validation/shear/shear_report.py force_chain_pictures writes the
# data): discs as grey circles, each contact (vermillion; wall contacts to the contact point) and
# bond (blue) as a line between the disc centres, its width by the class of |F| (column 6, 1..4).
# The key sits above the pictures (outside the data).
set datafile separator ','
largest = real(system("cat ".datadir."/largest_force_N.txt"))
widths = "0.4 1.0 2.0 3.5"
set size ratio -1
set autoscale fix
set xlabel "x [mm]"
set ylabel "y [mm]"
set style fill transparent solid 0.35 noborder
set label 1 sprintf("line width by |F| = (f_n^2 + f_t^2)^{1/2}; widest: |F| > %.3g N", 0.5 * largest) at screen 0.5, screen 0.03 center font ",9"
set multiplot layout 1,2 margins 0.07,0.98,0.16,0.93 spacing 0.08
do for [panel in "cs cv"] {
    set title (panel eq "cs" ? "constant stress, damage" : "constant volume, damage") font ",10"
    if (panel eq "cv") { set key at screen 0.5, screen 0.99 center top vertical maxrows 1 width 2 font ",9" samplen 2 noopaque nobox } else { unset key }
    plot datadir.'/'.panel.'_discs.csv' using ($1*1e3):($2*1e3):($3*1e3) with circles lc rgb "#a0a0a0" notitle, \
         for [k=1:4] datadir.'/'.panel.'_contacts.csv' using ($1*1e3):($2*1e3):($6 == k ? $3*1e3 : NaN):($4*1e3) \
             with vectors nohead lw real(word(widths, k)) lc rgb "#D55E00" title (k == 4 ? "contact (and wall contact)" : ""), \
         for [k=1:4] datadir.'/'.panel.'_walls.csv' using ($1*1e3):($2*1e3):($6 == k ? $3*1e3 : NaN):($4*1e3) \
             with vectors nohead lw real(word(widths, k)) lc rgb "#D55E00" notitle, \
         for [k=1:4] datadir.'/'.panel.'_bonds.csv' using ($1*1e3):($2*1e3):($6 == k ? $3*1e3 : NaN):($4*1e3) \
             with vectors nohead lw real(word(widths, k)) lc rgb "#0072B2" title (k == 4 ? "bond" : "")
}
unset multiplot
