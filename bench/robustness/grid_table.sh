#!/usr/bin/env bash
# The robustness grid's table (docs/robustness.md): for each scenario of a
# swarm_sweep grid (DIR/<scenario>/tau-adaptive/seed-*/), over its seeds:
# the loss measured (radio_faults.dropped_loss / sent; for runs without the
# fault wrapper, such as Cyclone's loss over DDS, 1 - gossip_received /
# gossip_sent of the last sample), the share of samples
# from tick FROM on (default 100,000) with one strongly connected overlay
# component, the median component count, the mean size of the largest
# component, the least in-degree seen, the mean
# item age of the last sample, and the plateau F_W (mean and 95% confidence
# half-width, Student t). Complete runs only (summary.json "complete": true).
set -uo pipefail
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
bench_positional 1 "usage: $0 GRID_DIR [FROM_TICK]" "$@"
grid="$1"; from="${2:-100000}"
ISORT="$(bench_awk_isort)"
tq() {  # two-sided 95% t quantile for n-1 degrees of freedom
  awk -v d="$1" 'BEGIN { split("12.706 4.303 3.182 2.776 2.571 2.447 2.365 2.306 2.262 2.228", t, " ");
    print (d >= 1 && d <= 10) ? t[d] : 1.96 }'
}
bench_table_head scenario seeds: "loss measured:" connected: "median components:" "largest component:" \
  "least in-degree:" "item age:" "plateau F_W (mean ± 95% CI)"
for sc in "$grid"/*/; do
  name=$(basename "$sc")
  rows=""
  for run in "$sc"tau-adaptive/seed-*/; do
    sum="$run/summary.json"; ts="$run/timeseries.csv"
    bench_complete "$run" || continue
    plateau=$(grep -o '"plateau": [0-9.e-]*' "$sum" | head -1 | awk '{print $2}')
    faults=$(sed -n '/"radio_faults"/,/}/p' "$sum")
    sent=$(grep -o '"sent": "*[0-9]*' <<<"$faults" | grep -o '[0-9]*$')
    lost=$(grep -o '"dropped_loss": "*[0-9]*' <<<"$faults" | grep -o '[0-9]*$')
    if [ -z "${sent:-}" ] || [ "${sent:-0}" -eq 0 ]; then  # no wrapper: what the robots counted
      gs=$(bench_col "$ts" gossip_sent)
      gr=$(bench_col "$ts" gossip_received)
      read -r sent lost < <(tail -n 1 "$ts" | awk -F, -v s="$gs" -v r="$gr" '{ print $s, $s - $r }')
      [ "${lost:-0}" -gt 0 ] || { sent=0; lost=0; }
    fi
    c=$(bench_col "$ts" overlay_components)
    d=$(bench_col "$ts" overlay_min_in_degree)
    l=$(bench_col "$ts" overlay_largest)
    a=$(bench_col "$ts" mean_item_age)
    stats=$(awk -F, -v c="$c" -v d="$d" -v l="$l" -v a="$a" -v f="$from" "$ISORT"'
      NR > 1 && $1 >= f {
        n++; k += ($c == 1); comp[n] = $c; big += $l; if (n == 1 || $d < mind) mind = $d; age = $a }
      END { if (!n) { print "- - - - -"; exit } isort(comp, n); printf "%.2f %d %.1f %d %.0f\n", k / n, comp[int((n + 1) / 2)], big / n, mind, age }' "$ts")
    rows+="${plateau} ${sent:-0} ${lost:-0} ${stats}"$'\n'
  done
  [ -n "$rows" ] || continue
  printf '%s' "$rows" | awk -v name="$name" -v t="$(tq $(( $(printf '%s' "$rows" | grep -c .) - 1 )))" "$ISORT"'
    { n++; p[n] = $1; s += $1; sent += $2; lost += $3; conn += $4; comp[n] = $5; big += $6; if (n == 1 || $7 < mind) mind = $7; age += $8 }
    END {
      m = s / n; v = 0; for (i = 1; i <= n; i++) v += (p[i] - m) ^ 2; sd = n > 1 ? sqrt(v / (n - 1)) : 0
      isort(comp, n)
      printf "| %s | %d | %s | %.2f | %d | %.1f | %d | %.0f | %.3f ± %.3f |\n", name, n,
        (sent > 0 ? sprintf("%.1f%%", 100 * lost / sent) : "-"), conn / n, comp[int((n + 1) / 2)], big / n, mind, age / n, m, t * sd / sqrt(n)
    }'
done
