# gnuplot script: Fig. 3 and Fig. 4 PNGs from the CSVs of act_plots.
# Call: gnuplot -e "dir='OUT'" plots.gp
set datafile separator ','
set terminal pngcairo size 1000,700 font 'Sans,10'
set grid
set key top left opaque box

set output dir.'/fig3_abfcu.png'
set multiplot layout 2,1 title 'Fig. 3: ABFCU zone-0 loop, proportional current law sampled at 70 Hz vs 140 Hz'
set ylabel 'metering valve position (mm)'
set xlabel ''
plot dir.'/fig3_abfcu.csv' u 1:2 w steps lw 1 lc rgb 'black' t 'demand', \
     '' u 1:3 w lp pt 7 ps 0.4 lw 1.5 lc rgb 'blue' t 'law at 70 Hz', \
     '' u 1:4 w lp pt 7 ps 0.4 lw 1.5 lc rgb 'red' t 'law at 140 Hz'
set ylabel 'zone-0 reheat fuel flow (kg/s)'
set xlabel 'time (s)'
plot dir.'/fig3_abfcu.csv' u 1:5 w l lw 1.5 lc rgb 'blue' t '70 Hz', \
     '' u 1:6 w l lw 1.5 lc rgb 'red' t '140 Hz'
unset multiplot

set output dir.'/fig4_mmv.png'
set multiplot layout 3,1 title 'Fig. 4: main metering valve, idle - max reheat - idle, proportional law at 140 Hz'
set ylabel 'position (mm)'
set xlabel ''
plot dir.'/fig4_mmv.csv' u 1:2 w l lw 2 lc rgb 'blue' t 'demand', \
     '' u 1:3 w l lw 1.2 lc rgb 'red' dt 2 t 'model position'
set ylabel 'position - demand (mm)'
plot dir.'/fig4_mmv.csv' u 1:4 w l lw 1 lc rgb 'dark-green' t 'tracking error'
set ylabel 'burner fuel flow (kg/s)'
set xlabel 'time (s)'
plot dir.'/fig4_mmv.csv' u 1:5 w l lw 1.5 lc rgb 'black' t 'wf to engine'
unset multiplot
