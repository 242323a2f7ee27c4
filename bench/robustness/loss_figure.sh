#!/usr/bin/env bash
# Plateau F_W and the overlay's connectivity against loss, independent and
# in bursts, from the robustness grid's table (grid_table.sh over a
# swarm_sweep folder with the season1-lossNN and season1-burstNN scenarios;
# gossip off drawn as a line). Writes PNG (gnuplot, pngcairo) and the points
# as a CSV beside it.
# usage: bench/robustness/loss_figure.sh GRID_DIR OUT.png
set -uo pipefail
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
bench_positional 2 "usage: $0 GRID_DIR OUT.png" "$@"
grid="$1"; png="$2"
bench_need_command gnuplot "apt-get install gnuplot-nox"
csv="${png%.png}.csv"
table=$(bash "$(bench_root)/bench/robustness/grid_table.sh" "$grid") || exit 2
# | season1-loss50 | 5 | 50.0% | 0.98 | 1 | 0 | 419 | 0.254 ± 0.016 |
echo "kind,loss_percent,connected,plateau_fw,ci95" >"$csv"
awk -F'|' '$2 ~ /season1-(loss|burst)[0-9]+/ {
    name = $2; gsub(/ /, "", name); kind = (name ~ /burst/) ? "burst" : "independent"
    loss = name; sub(/.*(loss|burst)/, "", loss)
    split($10, p, "±"); gsub(/ /, "", p[1]); gsub(/ /, "", p[2]); conn = $5; gsub(/ /, "", conn)
    printf "%s,%d,%s,%s,%s\n", kind, loss + 0, conn, p[1], p[2] }' <<<"$table" | sort -t, -k1,1 -k2,2n >>"$csv"
off=$(awk -F'|' '$2 ~ /gossip-off/ { split($10, p, "±"); gsub(/ /, "", p[1]); print p[1] }' <<<"$table")
gnuplot <<GP
set terminal pngcairo size 1000,520 font ',10'
set output '$png'
set datafile separator ','
set xlabel 'radio loss (%)'
set ylabel 'plateau F_W (mean over seeds, 95% CI)'
set y2label 'share of samples with one connected overlay'
set yrange [0:0.35]
set y2range [0:1.05]
set ytics nomirror
set y2tics 0.2
set xrange [-5:95]
set key bottom left
${off:+set arrow 1 from -5, $off to 95, $off nohead dt 3 lc rgb 'gray40'}
${off:+set label 1 'gossip off' at 60, $off + 0.01}
plot '< grep ^independent, $csv' using 2:4:5 with yerrorlines lw 2 lc 1 title 'F_W, independent loss', \
     '< grep ^burst, $csv' using (\$2 + 1):4:5 with yerrorlines lw 2 lc 2 title 'F_W, bursts of 10', \
     '< grep ^independent, $csv' using 2:3 axes x1y2 with linespoints dt 2 lc 1 title 'connected, independent', \
     '< grep ^burst, $csv' using 2:3 axes x1y2 with linespoints dt 2 lc 2 title 'connected, bursts'
GP
echo "$png (points in $csv)"
