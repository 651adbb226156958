# Lees' degree of angularity per cluster type: our two corner conventions and the paper's values.
# Data: angularity.csv (type,index,rounded_hull,tangent_polygon,paper; "nan" where the paper has none).
set datafile separator ','
set datafile missing 'nan'
set xlabel "cluster type"
set ylabel "Lees' degree of angularity (one view)"
set xrange [-0.5:7.5]
set yrange [0:900]
set key outside below center horizontal maxcols 2
plot datadir.'/angularity.csv' using 2:3:xticlabels(1) with points lt 1 ps 1.6 title "dem2d: tips on the rounded outline", \
     datadir.'/angularity.csv' using 2:4 with points lt 3 ps 1.6 title "dem2d: tips at the tangent lines' apex", \
     datadir.'/angularity.csv' using 2:5 with points lt 2 ps 2 title "paper (Section IV.E, ref. [3])"
