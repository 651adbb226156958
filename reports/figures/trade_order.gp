# What the step changes (validation/trade/trade_report.py): ensemble means over the seeds, with their
# 95 % Student t intervals, of the deterministic measures against the step, log-log: the largest
# |energy audit residual| of the constant-stress and the constant-volume runs, and the distance of
# the final positions to the reference step's run after 120 and 1200 dt_crit (over the grain size).
# order.csv: dt_fraction, then per series (cs energy, cv energy, divergence 120, divergence 1200) three
# columns mean, low, high (NaN where not measured or zero, e.g. the reference step's own divergence)
set datafile separator ','
set logscale xy
set format y "10^{%L}"
set xlabel "step dt / dt_{crit} [-]"
set ylabel "measure [-]"
set key outside below center horizontal maxcols 2 font ",9" samplen 2
set bmargin 10
d = datadir.'/order.csv'
plot d using 1:2:3:4 with yerrorlines lt 1 title "energy audit |residual|, constant stress", \
     d using 1:5:6:7 with yerrorlines lt 3 title "energy audit |residual|, constant volume + damage", \
     d using 1:8:9:10 with yerrorlines lt 4 title "position distance to the reference step / d, 120 dt_{crit}", \
     d using 1:11:12:13 with yerrorlines lt 5 title "position distance to the reference step / d, 1200 dt_{crit}"
