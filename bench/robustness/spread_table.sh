#!/usr/bin/env bash
# Lineage spread over the robustness grid (docs/robustness.md, "Spread"):
# for each scenario of DIR (swarm_sweep layout) whose runs hold child rows
# in evaluations.csv, `swarm_report --spread --csv` over each run (founders
# every EVERY ticks, default 2,000), the founders from tick FROM on (default
# 100,000: before, lineages start from random genomes) pooled over the
# seeds: how many, the share whose lineage reached 50% and 90% of the
# robots, and the median and 90th percentile of the ticks it took.
set -uo pipefail
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
bench_positional 1 "usage: $0 GRID_DIR [EVERY_TICKS] [FROM_TICK] [BUILD]" "$@"
grid="$1"; every="${2:-2000}"; from="${3:-100000}"
report="${4:-$(bench_root)/build}/bin/swarm_report"
bench_table_head scenario seeds: founders: "reached 50%:" "ticks to 50%: median, 90th pct" "reached 90%:" \
  "ticks to 90%: median, 90th pct"
for sc in "$grid"/*/; do
  name=$(basename "$sc")
  seeds=0
  all=""
  for run in "$sc"tau-adaptive/seed-*/; do
    bench_complete "$run" || continue
    [ -f "$run/evaluations.csv" ] || [ -f "$run/evaluations.csv.zst" ] || continue
    seeds=$((seeds + 1))
    all+=$("$report" --spread "$run" --every-ticks "$every" --csv | awk -F, -v f="$from" 'NR > 1 && $1 >= f')$'\n'
  done
  [ $seeds -gt 0 ] || continue
  printf '%s' "$all" | awk -F, -v name="$name" -v seeds="$seeds" "$(bench_awk_isort)"'
    function q(v, k, p) { return k ? v[int((k - 1) * p) + 1] : "-" }
    NF >= 6 { n++; if ($5 != "") h[++nh] = $5; if ($6 != "") g[++ng] = $6 }
    END { isort(h, nh); isort(g, ng)
          printf "| %s | %d | %d | %.2f | %s, %s | %.2f | %s, %s |\n", name, seeds, n, n ? nh / n : 0,
            q(h, nh, 0.5), q(h, nh, 0.9), n ? ng / n : 0, q(g, ng, 0.5), q(g, ng, 0.9) }'
done
