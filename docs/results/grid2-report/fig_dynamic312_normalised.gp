# fig_dynamic312_normalised: dynamic312: F_W / static plateau of the season (mean over seeds, 95% CI)
# Written by swarm_report; re-plot with: gnuplot fig_dynamic312_normalised.gp (in this folder)
set terminal pngcairo size 1100,620 font ',11' noenhanced
set output 'fig_dynamic312_normalised.png'
set title 'dynamic312: F_W / static plateau of the season (mean over seeds, 95% CI)'
set grid
set key outside right top
set xlabel 'time (million ticks)'
set ylabel 'F_W / static plateau'
set style fill transparent solid 0.18 noborder
set arrow from graph 0, first 1 to graph 1, first 1 nohead dt 3 lc rgb 'gray50'
set label 'season 3' at 0, graph 0.96 offset character 0.6, 0
set arrow from 2, graph 0 to 2, graph 1 nohead dt 2 lw 1.5 lc rgb 'gray30'
set label 'season 1' at 2, graph 0.96 offset character 0.6, 0
set arrow from 4, graph 0 to 4, graph 1 nohead dt 2 lw 1.5 lc rgb 'gray30'
set label 'season 2' at 4, graph 0.96 offset character 0.6, 0
plot 'fig_dynamic312_normalised.dat' index 0 using ($1/1000000):3:4 with filledcurves fc rgb '#e41a1c' notitle, \
     '' index 0 using ($1/1000000):2 with lines lw 2 lc rgb '#e41a1c' title 'tau-fixed-64 (n=3)', \
     '' index 1 using ($1/1000000):3:4 with filledcurves fc rgb '#4daf4a' notitle, \
     '' index 1 using ($1/1000000):2 with lines lw 2 lc rgb '#4daf4a' title 'tau-fixed-256 (n=3)', \
     '' index 2 using ($1/1000000):3:4 with filledcurves fc rgb '#984ea3' notitle, \
     '' index 2 using ($1/1000000):2 with lines lw 2 lc rgb '#984ea3' title 'tau-fixed-1024 (n=3)', \
     '' index 3 using ($1/1000000):3:4 with filledcurves fc rgb '#000000' notitle, \
     '' index 3 using ($1/1000000):2 with lines lw 3 lc rgb '#000000' title 'tau-adaptive (n=3)'
