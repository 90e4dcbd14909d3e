# gnuplot script of the main job (make run): reads OUT/trace.csv, writes
# OUT/speed_loop.png and OUT/round_trip.png.  Call with -e "out='DIR'".
set datafile separator ','
set terminal pngcairo size 1100,700 font ',10'
set grid
set key outside top center horizontal
set output out.'/speed_loop.png'
set title 'DECU foundation speed loop over the engine I/O buses (lockstep)'
set xlabel 'simulated time, s'
set ylabel 'N2 sent by the rig, rpm'
set y2label 'MFMU torque-motor current from the DECU, mA'
set y2tics
set ytics nomirror
e1 = "< awk -F, '$3==1' ".out."/trace.csv"
e2 = "< awk -F, '$3==2' ".out."/trace.csv"
plot e1 using 2:4 with lines lw 2 title 'engine 1 N2', \
     e1 using 2:5 axes x1y2 with lines lw 2 title 'engine 1 MFMU current', \
     e2 using 2:5 axes x1y2 with lines dt 2 title 'engine 2 MFMU current'
set output out.'/round_trip.png'
unset y2label
unset y2tics
set title 'Lockstep round trip per minor frame (rig SIM_SYNC to DECU_SYNC_ACK, wall clock)'
set ylabel 'round trip, us'
set logscale y
plot e1 using 2:6 with points pt 7 ps 0.2 title 'engine 1', \
     e2 using 2:6 with points pt 7 ps 0.2 title 'engine 2'
