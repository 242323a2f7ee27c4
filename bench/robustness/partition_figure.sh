#!/usr/bin/env bash
# F_W and the overlay's components over time around a partition: the mean
# over seeds of each scenario's timeseries.csv (a swarm_sweep folder), the
# partition's window shaded. Writes PNG (gnuplot, pngcairo) and the means
# as a CSV beside it. The window's label is $WINDOW (default "partition"):
# the crash grid's figure uses the same script, WINDOW=dead.
# usage: bench/robustness/partition_figure.sh RUNS OUT.png [FROM_TICK TO_TICK] [SCENARIO...]
set -uo pipefail
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
bench_positional 2 "usage: $0 RUNS OUT.png [FROM TO] [SCENARIO...]" "$@"
runs="$1"; png="$2"
from="${3:-1200000}"; to="${4:-1800000}"
shift $(( $# < 4 ? $# : 4 ))
scenarios=("$@")
[ ${#scenarios[@]} -eq 0 ] && scenarios=(season1-partition season1-partition-seed-contact)
bench_need_command gnuplot "apt-get install gnuplot-nox"
csv="${png%.png}.csv"
echo "scenario,tick,fitness_w,overlay_components,seeds" >"$csv"
for s in "${scenarios[@]}"; do
  files=("$runs/$s"/tau-*/seed-*/timeseries.csv)
  [ -f "${files[0]}" ] || { echo "no runs of $s in $runs" >&2; exit 2; }
  # Columns found by name: fitness_w and overlay_components.
  awk -F, -v s="$s" '
    FNR == 1 { for (i = 1; i <= NF; i++) { if ($i == "fitness_w") f = i; if ($i == "overlay_components") c = i }; next }
    { fw[$1] += $f; oc[$1] += $c; n[$1]++ }
    END { for (t in n) printf "%s,%d,%.6f,%.3f,%d\n", s, t, fw[t] / n[t], oc[t] / n[t], n[t] }' \
    "${files[@]}" | sort -t, -k2,2n >>"$csv"
done
plots=""
k=0
for s in "${scenarios[@]}"; do
  k=$((k + 1))
  [ -n "$plots" ] && plots+=", "
  plots+="'< grep ^$s, $csv' using (\$2/1e6):3 with lines lw 2 lc $k title '$s: F_W', "
  plots+="'< grep ^$s, $csv' using (\$2/1e6):4 axes x1y2 with steps dt 2 lc $k title '$s: components'"
done
gnuplot <<GP
set terminal pngcairo size 1000,520 font ',10'
set output '$png'
set datafile separator ','
set xlabel 'tick (millions)'
set ylabel 'F_W (mean over seeds)'
set y2label 'overlay components (mean over seeds)'
set y2range [0:${Y2MAX:-3}]
set y2tics 1
set ytics nomirror
set key bottom right
set object 1 rectangle from $from/1e6, graph 0 to $to/1e6, graph 1 behind fillcolor rgb '#eeeeee' fillstyle solid noborder
set label 1 '${WINDOW:-partition}' at ($from + $to)/2e6, graph 0.95 center
plot $plots
GP
echo "$png (means in $csv)"
