#!/usr/bin/env bash
# Around a partition of the robustness grid (docs/robustness.md): for each
# scenario of DIR (swarm_sweep layout) whose runs split the swarm during
# [FROM, TO) (defaults 1,200,000 and 1,800,000): per seed the share of the
# samples in the partition's second half with more than one overlay
# component, the ticks from TO to the first sample with one component
# ("never" within the run), and the mean F_W over the 200,000 ticks before
# the partition, its last 200,000 ticks and the run's last 200,000.
set -uo pipefail
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
bench_positional 1 "usage: $0 GRID_DIR [FROM TO]" "$@"
grid="$1"; from="${2:-1200000}"; to="${3:-1800000}"
bench_table_head scenario seed: "split (2nd half):" "one component again after" "F_W before:" "F_W at its end:" \
  "F_W at the run's end:"
for run in "$grid"/*/tau-adaptive/seed-*/; do
  bench_complete "$run" || continue
  ts="$run/timeseries.csv"
  name=$(basename "$(dirname "$(dirname "$run")")"); seed=$(basename "$run"); seed=${seed#seed-}
  c=$(bench_col "$ts" overlay_components)
  w=$(bench_col "$ts" fitness_w)
  awk -F, -v c="$c" -v w="$w" -v a="$from" -v b="$to" -v name="$name" -v seed="$seed" '
    NR == 1 { next }
    { last = $1; t[NR] = $1; fw[NR] = $w }
    $1 >= (a + b) / 2 && $1 < b { n++; k += ($c > 1) }
    $1 >= b && heal == "" && $c == 1 { heal = $1 - b }
    $1 >= a - 200000 && $1 < a { s1 += $w; n1++ }
    $1 >= b - 200000 && $1 < b { s2 += $w; n2++ }
    END {
      for (i in t) if (t[i] > last - 200000) { s3 += fw[i]; n3++ }
      printf "| %s | %s | %.2f | %s | %.3f | %.3f | %.3f |\n", name, seed, n ? k / n : 0,
        heal == "" ? "never" : heal " ticks", n1 ? s1 / n1 : 0, n2 ? s2 / n2 : 0, n3 ? s3 / n3 : 0
    }' "$ts"
done
