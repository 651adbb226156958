# Breakage factor vs sliding work per unit area (paper Figure 4), every damage case.
set datafile separator ','
series = system("cat ".datadir."/series.txt")
grain(s) = s[1:strstrt(s, "_") - 1]
dense(s) = strstrt(s, "dense") > 0
cs(s) = strstrt(s, "_cs_") > 0
colour(s) = grain(s) eq "C3" ? 1 : grain(s) eq "C4" ? 3 : grain(s) eq "C5A" ? 2 : 5
set xlabel "sliding work per unit area [J/m^2]"
set ylabel "breakage factor B (paper D_{50})"
set key outside below center horizontal maxcols 2 font ",9" samplen 2
plot for [s in series] datadir.'/'.s.'.csv' using 1:2 with lines lc colour(s) dt 2-dense(s) lw (cs(s) ? 3 : 1.2) title s noenhanced
