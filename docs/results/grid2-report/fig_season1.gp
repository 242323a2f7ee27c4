# fig_season1: season1: F_W per tau setting (mean over seeds, 95% CI)
# Written by swarm_report; re-plot with: gnuplot fig_season1.gp (in this folder)
set terminal pngcairo size 1100,620 font ',11' noenhanced
set output 'fig_season1.png'
set title 'season1: F_W per tau setting (mean over seeds, 95% CI)'
set grid
set key outside right top
set xlabel 'time (million ticks)'
set ylabel 'F_W (smoothed swarm fitness)'
set style fill transparent solid 0.18 noborder
plot 'fig_season1.dat' index 0 using ($1/1000000):3:4 with filledcurves fc rgb '#e41a1c' notitle, \
     '' index 0 using ($1/1000000):2 with lines lw 2 lc rgb '#e41a1c' title 'tau-fixed-64 (n=5)', \
     '' index 1 using ($1/1000000):3:4 with filledcurves fc rgb '#ff7f00' notitle, \
     '' index 1 using ($1/1000000):2 with lines lw 2 lc rgb '#ff7f00' title 'tau-fixed-128 (n=5)', \
     '' index 2 using ($1/1000000):3:4 with filledcurves fc rgb '#4daf4a' notitle, \
     '' index 2 using ($1/1000000):2 with lines lw 2 lc rgb '#4daf4a' title 'tau-fixed-256 (n=5)', \
     '' index 3 using ($1/1000000):3:4 with filledcurves fc rgb '#377eb8' notitle, \
     '' index 3 using ($1/1000000):2 with lines lw 2 lc rgb '#377eb8' title 'tau-fixed-512 (n=5)', \
     '' index 4 using ($1/1000000):3:4 with filledcurves fc rgb '#984ea3' notitle, \
     '' index 4 using ($1/1000000):2 with lines lw 2 lc rgb '#984ea3' title 'tau-fixed-1024 (n=5)', \
     '' index 5 using ($1/1000000):3:4 with filledcurves fc rgb '#a65628' notitle, \
     '' index 5 using ($1/1000000):2 with lines lw 2 lc rgb '#a65628' title 'tau-fixed-2048 (n=5)', \
     '' index 6 using ($1/1000000):3:4 with filledcurves fc rgb '#000000' notitle, \
     '' index 6 using ($1/1000000):2 with lines lw 3 lc rgb '#000000' title 'tau-adaptive (n=5)'
