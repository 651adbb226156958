# Restitution against damping ratio: measured (points) vs the no-tension closed form (line).
set datafile separator ','
set xlabel "damping ratio {/Symbol z} [-]"
set ylabel "coefficient of restitution e [-]"
set xrange [0:1]
set yrange [0:1.05]
set key outside below center horizontal maxcols 2
e(z) = z <= 0 ? 1 : exp(-2*z*acos(z)/sqrt(1-z*z))
plot e(x) with lines lt 2 title "closed form, force-ends-contact", \
     datadir.'/restitution.csv' using ($1==0 ? $2 : 1/0):3 with points lt 1 pt 7 ps 1.5 title "disc-disc, 500 steps/contact", \
     datadir.'/restitution.csv' using ($1==1 ? $2 : 1/0):3 with points lt 3 pt 5 ps 1.2 title "disc-wall, 500 steps/contact", \
     datadir.'/restitution.csv' using ($1==0 ? $2 : 1/0):4 with points lt 1 pt 6 ps 1.5 title "disc-disc, 50 steps/contact", \
     datadir.'/restitution.csv' using ($1==1 ? $2 : 1/0):4 with points lt 3 pt 4 ps 1.2 title "disc-wall, 50 steps/contact"
