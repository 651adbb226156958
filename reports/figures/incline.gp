# Disc on an incline: downhill velocity and rim speed against time, with the closed forms.
set datafile separator ','
set xlabel "time t [s]"
set ylabel "speed [m/s]"
set key outside below center horizontal maxcols 2
g = 9.81
plot datadir.'/incline.csv' using ($1==0 ? $2 : 1/0):3 with lines lt 1 lw 2 title "rolling (20°, {/Symbol m}=0.4): velocity", \
     datadir.'/incline.csv' using ($1==0 ? $2 : 1/0):4 every 4 with points lt 1 pt 6 title "rolling: rim speed {/Symbol w}r", \
     datadir.'/incline.csv' using ($1==1 ? $2 : 1/0):3 with lines lt 3 lw 2 title "sliding (60°, {/Symbol m}=0.2): velocity", \
     datadir.'/incline.csv' using ($1==1 ? $2 : 1/0):4 every 4 with points lt 3 pt 4 title "sliding: rim speed {/Symbol w}r", \
     (2./3.)*g*sin(20*pi/180)*x with lines lt 2 title "closed forms", \
     g*(sin(60*pi/180)-0.2*cos(60*pi/180))*x with lines lt 2 notitle, \
     2*0.2*g*cos(60*pi/180)*x with lines lt 2 notitle
