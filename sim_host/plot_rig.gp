# gnuplot script of a rig run: seven PNGs per engine from OUT/engineN.csv
# (speeds, temperatures, thrust, fuel flows, nozzle and vanes, subsystems, EMU).
# Optional: ev=N draws every N-th frame (default: every frame up to 6000
# frames, else at least 3000 points a curve).
# Call: gnuplot -e "out='DIR'; eng=1; title='...'" sim_host/plot_rig.gp
set datafile separator ','
set datafile columnheaders
set terminal pngcairo size 1200,650 font ',10'
set grid
set key outside top center horizontal
set xlabel 'simulated time, s'
f = sprintf('%s/engine%d.csv', out, eng)
pre = sprintf('%s/engine%d_', out, eng)
if (!exists("title")) title = 'rig run'
# A long run is drawn with every ev-th frame, at least 3000 points a curve
# (three or more per pixel of the plot area: the same picture; a spike of a
# single frame can fall between two points). Drawing every frame cost about
# 5 s of CPU per engine for a 92 s run, two thirds of test_rig_accept's time;
# ev=1 on the command line draws every frame.
if (!exists("ev")) { stats f using 1 nooutput; ev = (STATS_records > 6000) ? int(STATS_records / 3000) : 1 }

set output pre.'speeds.png'
set title sprintf('Engine %d spool speeds and PLA (%s)', eng, title)
set ylabel 'speed, % of 100 % speed'
set y2label 'PLA, deg'
set ytics nomirror
set y2tics
plot f every ev using 't_s':'n2_pct' with lines lw 2 title 'N2', \
     '' every ev using 't_s':'n1_pct' with lines lw 2 title 'N1', \
     '' every ev using 't_s':'pla_deg' axes x1y2 with lines dt 2 lc rgb '#777777' title 'PLA'

set output pre.'temps.png'
set title sprintf('Engine %d turbine blade temperature (%s)', eng, title)
set ylabel 'temperature, K'
set y2label 'DECU engine state / reheat state'
plot f every ev using 't_s':'tbt_k' with lines lw 2 title 'TBT (plant)', \
     '' every ev using 't_s':'tbt_a_k' with lines lw 1 title 'TBT lane A (bus)', \
     '' every ev using 't_s':'tbt_b_k' with lines lw 1 dt 2 title 'TBT lane B (bus)', \
     '' every ev using 't_s':'eng_state' axes x1y2 with steps lc rgb '#999999' title 'eng state', \
     '' every ev using 't_s':'rh_state' axes x1y2 with steps dt 3 lc rgb '#cc6600' title 'rh state'

set output pre.'thrust.png'
set title sprintf('Engine %d net thrust and P3 (%s)', eng, title)
set ylabel 'net thrust, kN'
set y2label 'P3, kPa'
plot f every ev using 't_s':'fn_kn' with lines lw 2 title 'FN', \
     '' every ev using 't_s':'p3_kpa' axes x1y2 with lines lw 1 title 'P3'

set output pre.'fuel.png'
set title sprintf('Engine %d fuel flows (%s)', eng, title)
set ylabel 'fuel flow, kg/s'
set y2label 'flame / reheat lit'
plot f every ev using 't_s':'wf_kgps' with lines lw 2 title 'main fuel (to burner)', \
     '' every ev using 't_s':'wf_dem_kgps' with lines dt 2 title 'main fuel demand (DECU)', \
     '' every ev using 't_s':'wfr_meter_kgps' with lines lw 2 title 'reheat fuel metered', \
     '' every ev using 't_s':'wfr_kgps' with lines dt 3 title 'reheat fuel burnt', \
     '' every ev using 't_s':'flame' axes x1y2 with steps lc rgb '#aa0000' title 'main flame', \
     '' every ev using 't_s':'rh_lit' axes x1y2 with steps lc rgb '#ff8800' title 'reheat lit'

set output pre.'geometry.png'
set title sprintf('Engine %d nozzle and guide vanes (%s)', eng, title)
set ylabel 'actuator position, fraction of stroke'
set y2label 'A8, m^2 / VIGV, deg closed / 100'
plot f every ev using 't_s':'noz_pos' with lines lw 2 title 'nozzle position', \
     '' every ev using 't_s':'noz_dem' with lines dt 2 title 'nozzle demand', \
     '' every ev using 't_s':'vigv_pos' with lines lw 2 title 'VIGV position', \
     '' every ev using 't_s':'vigv_dem' with lines dt 2 title 'VIGV demand', \
     '' every ev using 't_s':'a8_m2' axes x1y2 with lines lw 1 title 'A8 (m^2)', \
     '' every ev using 't_s':(column('vigv_deg')/100.0) axes x1y2 with lines lw 1 title 'VIGV angle / 100'

set output pre.'subsystems.png'
set title sprintf('Engine %d oil, hydraulics, vibration (model/sub; %s)', eng, title)
set ylabel 'oil pressure, kPa / oil temperature, K'
set y2label 'vibration, mm/s / hydraulic, MPa'
plot f every ev using 't_s':'p_oil_kpa' with lines lw 2 title 'oil pressure (plant)', \
     '' every ev using 't_s':'poil_kpa' with lines lw 1 dt 2 title 'oil pressure (bus)', \
     '' every ev using 't_s':'t_oil_k' with lines lw 2 title 'oil temperature (plant)', \
     '' every ev using 't_s':'toil_k' with lines lw 1 dt 2 title 'oil temperature (bus)', \
     '' every ev using 't_s':'vib_rd_mmps' axes x1y2 with lines lw 1 title 'vibration (bus)', \
     '' every ev using 't_s':'p_hyd_mpa' axes x1y2 with lines lw 2 title 'hydraulic pressure'

set output pre.'emu.png'
set title sprintf('Engine %d EMU: tracked vibration, LCF, cautions (DECU%d_EMU_*, _WARN; %s)', eng, eng, title) noenhanced
set key noenhanced
set ylabel 'once-per-rev vibration, mm/s'
set y2label 'LCF cycles (equivalent) / caution flags'
set y2tics
plot f every ev using 't_s':'vib_lp_1x_mmps' with lines lw 2 title 'LP 1/rev (plant)', \
     '' every ev using 't_s':'vib_hp_1x_mmps' with lines lw 2 title 'HP 1/rev (plant)', \
     '' every ev using 't_s':'emu_vib_lp_mmps' with lines lw 1 dt 2 title 'LP (EMU word)', \
     '' every ev using 't_s':'emu_vib_hp_mmps' with lines lw 1 dt 2 title 'HP (EMU word)', \
     '' every ev using 't_s':'emu_lcf_equiv' axes x1y2 with steps lw 2 title 'LCF equivalent cycles', \
     '' every ev using 't_s':(column('emu_vib_lp_state')/2.0) axes x1y2 with steps lw 1 title 'LP state / 2 (1 = WARNING)', \
     '' every ev using 't_s':(int(column('decu_warn'))/4096 % 2 + 0.02) axes x1y2 with steps lw 1 title 'caut_vib_high', \
     '' every ev using 't_s':(int(column('decu_warn'))/8 % 2 + 0.04) axes x1y2 with steps lw 1 title 'warn_oil_press_low'
