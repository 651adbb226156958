# Breakage factor vs sliding work per unit area for W0 = 1e6 .. 1e8 J/m^3 (C5A dense; thick: constant
# stress, thin: constant volume); one colour per W0.
set datafile separator ','
series = system("cat ".datadir."/series.txt")
cs(s) = strstrt(s, "_cs_") > 0
w0(s) = s[strstrt(s, "W0_") + 3:strlen(s)]
colour(s) = w0(s) eq "1e6" ? 2 : w0(s) eq "3e6" ? 4 : w0(s) eq "1e7" ? 1 : w0(s) eq "3e7" ? 3 : 5
set logscale x
set xlabel "sliding work per unit area [J/m^2]"
set ylabel "breakage factor B (paper D_{50})"
set key outside below center horizontal maxcols 2 font ",9" samplen 2
plot for [s in series] datadir.'/'.s.'.csv' using 1:2 with lines lc colour(s) lw (cs(s) ? 3 : 1.2) title s noenhanced
