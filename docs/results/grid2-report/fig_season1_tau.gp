# fig_season1_tau: season1: tau in the self-adaptive runs (mean over 5 seeds)
# Written by swarm_report; re-plot with: gnuplot fig_season1_tau.gp (in this folder)
set terminal pngcairo size 1100,620 font ',11' noenhanced
set output 'fig_season1_tau.png'
set title 'season1: tau in the self-adaptive runs (mean over 5 seeds)'
set grid
set key outside right top
set xlabel 'time (million ticks)'
set ylabel 'fraction of robots (tau of the latest evaluation)'
set yrange [0:1]
set ytics nomirror
set style fill solid 0.85 noborder
set y2label 'mean tau (ticks, log scale)'
set logscale y2 2
set y2tics
plot 'fig_season1_tau.dat' using ($1/1000000):(0):2 with filledcurves fc rgb '#440154' title 'tau < 32', \
     '' using ($1/1000000):2:3 with filledcurves fc rgb '#46327e' title 'tau 32-63', \
     '' using ($1/1000000):3:4 with filledcurves fc rgb '#365c8d' title 'tau 64-127', \
     '' using ($1/1000000):4:5 with filledcurves fc rgb '#277f8e' title 'tau 128-255', \
     '' using ($1/1000000):5:6 with filledcurves fc rgb '#1fa187' title 'tau 256-511', \
     '' using ($1/1000000):6:7 with filledcurves fc rgb '#4ac16d' title 'tau 512-1023', \
     '' using ($1/1000000):7:8 with filledcurves fc rgb '#a0da39' title 'tau 1024-2047', \
     '' using ($1/1000000):8:9 with filledcurves fc rgb '#fde725' title 'tau >= 2048', \
     '' using ($1/1000000):10 axes x1y2 with lines lw 3 lc rgb '#d62728' title 'mean tau (right axis)'
