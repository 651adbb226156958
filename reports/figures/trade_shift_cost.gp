# Speed/accuracy trade of one knob (validation/trade/trade_report.py): the paired shift of the ensemble
# mean of each macroscopic measure against the knob's reference setting, with its 95 % Student t
# interval, over the seed spread of the reference setting (the standard deviation over the seeds),
# vs the setting's mean CPU time per run. Shaded band: +- the verdict's fraction of the seed spread
# (indistinguishable: the interval contains 0 and is no longer than the band is tall); grey dotted
# lines: one seed spread.
# shift.csv: setting,cost_s, then per measure (peak, steady, profile, dilation, normal, B) three
# columns z, z_low, z_high = shift / spread and its interval / spread (NaN where not measured)
# band.csv: cost_s,fraction (two rows spanning the cost range)
set datafile separator ','
set logscale x
set xlabel "cost: mean CPU time of a run of the setting [s]"
set ylabel "shift of the ensemble mean / seed spread [-]"
set key outside below center horizontal maxcols 3 font ",9" samplen 2
set bmargin 9
set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
d = datadir.'/shift.csv'
b = datadir.'/band.csv'
plot b using 1:(-$2):2 with filledcurves fc rgb "#d4d4d4" fs solid 1.0 noborder title "indistinguishable band", \
     b using 1:(1) with lines lt 7 title "one seed spread", \
     b using 1:(-1) with lines lt 7 notitle, \
     b using 1:(0) with lines lt 8 lw 0.8 notitle, \
     d using 2:3:4:5 with yerrorlines lt 1 title "peak shear force", \
     d using 2:6:7:8 with yerrorlines lt 3 title "steady shear force", \
     d using 2:9:10:11 with yerrorlines lt 4 title "layer profile", \
     d using 2:12:13:14 with yerrorlines lt 5 title "dilation", \
     d using 2:15:16:17 with yerrorlines lt 6 title "steady normal force", \
     d using 2:18:19:20 with yerrorlines lt 2 title "breakage factor B", \
     d using 2:3:1 with labels offset 0,1.2 font ",9" notitle noenhanced
