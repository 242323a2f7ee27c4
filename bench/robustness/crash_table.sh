#!/usr/bin/env bash
# Around the crashes of the robustness grid (docs/robustness.md): for each
# scenario of DIR (swarm_sweep layout) whose robots die at FROM and, in the
# restart scenarios, come back at TO (defaults 1,200,000 and 1,800,000):
# per scenario the mean over its seeds of the robots present and the
# overlay's largest component in the dead window's second half and at the
# run's end, and the mean F_W over the 200,000 ticks before FROM, the last
# 200,000 before TO and the run's last 200,000.
set -uo pipefail
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
bench_positional 1 "usage: $0 GRID_DIR [FROM TO]" "$@"
grid="$1"; from="${2:-1200000}"; to="${3:-1800000}"; span="${SPAN:-200000}"
bench_table_head scenario seeds: "present (dead window):" "largest component (dead window):" "present (end):" \
  "largest component (end):" "F_W before:" "F_W before TO:" "F_W at the run's end:"
for dir in "$grid"/*/; do
  name=$(basename "$dir")
  runs=()
  for run in "$dir"tau-adaptive/seed-*/; do
    bench_complete "$run" && runs+=("$run/timeseries.csv")
  done
  [ ${#runs[@]} -gt 0 ] || continue
  ts="${runs[0]}"
  awk -F, -v p="$(bench_col "$ts" robots_present)" -v l="$(bench_col "$ts" overlay_largest)" -v w="$(bench_col "$ts" fitness_w)" \
      -v a="$from" -v b="$to" -v span="$span" -v name="$name" -v seeds="${#runs[@]}" '
    FNR == 1 { next }
    { if ($1 > last) last = $1; t[++n] = $1; fw[n] = $w; pr[n] = $p; lg[n] = $l }
    $1 >= (a + b) / 2 && $1 < b { dp += $p; dl += $l; dn++ }
    $1 >= a - span && $1 < a { s1 += $w; n1++ }
    $1 >= b - span && $1 < b { s2 += $w; n2++ }
    END {
      for (i = 1; i <= n; i++) if (t[i] > last - span) { s3 += fw[i]; n3++ }
      for (i = 1; i <= n; i++) if (t[i] == last) { ep += pr[i]; el += lg[i]; en++ }
      printf "| %s | %d | %.1f | %.1f | %.1f | %.1f | %.3f | %.3f | %.3f |\n", name, seeds, dp / dn, dl / dn,
        ep / en, el / en, s1 / n1, s2 / n2, s3 / n3
    }' "${runs[@]}"
done
