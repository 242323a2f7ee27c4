#!/usr/bin/env bash
# How many exchange periods the overlay needs to be one strongly connected
# component again after a partition heals (docs/robustness.md): the one-
# process swarm, N robots (default 10), the radio split into 2 groups for
# [6000, 12000), the overlay sampled every 20 ticks, over seeds 1..K
# (default 20); --seed-contact P sets newscast's seed_contact (default 0, as
# specified). Prints per seed the ticks from the heal to the first sample
# with one component (and in exchange periods of 100 ticks), then the median
# and the largest. "never" when it does not heal within the run.
set -uo pipefail
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
root="$(bench_root)"
robots=10; seeds=20; bin="$root/build"; ticks=24000; seed_contact=0
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) bench_value "$@"; robots="$2"; shift 2 ;;
    --seeds) bench_value "$@"; seeds="$2"; shift 2 ;;
    --ticks) bench_value "$@"; ticks="$2"; shift 2 ;;
    --bin) bench_value "$@"; bin="$2"; shift 2 ;;
    --seed-contact) bench_value "$@"; seed_contact="$2"; shift 2 ;;
    --help|-h) echo "usage: $0 [--robots N] [--seeds K] [--ticks T] [--seed-contact P] [--bin BUILD]"; exit 0 ;;
    *) bench_die 2 "unknown option $1" ;;
  esac
done
bench_work swarm-heal
cat >"$work/exp.txtpb" <<CFG
robots: $robots
ticks: $ticks
seasons: [2]
output { sample_step: 20 window: 1000 evaluations: "none" }
radio { partition { groups: 2 from_tick: 6000 to_tick: 12000 } }
newscast { seed_contact: $seed_contact }
CFG
: >"$work/heals"
for s in $(seq "$seeds"); do
  bench_run "$bin/bin/swarm_run" --config "$work/exp.txtpb" --seed "$s" --out "$work/run-$s" --quiet >/dev/null 2>&1 ||
    { echo "seed $s: swarm_run failed" >&2; exit 1; }
  ts="$work/run-$s/timeseries.csv"
  c=$(bench_col "$ts" overlay_components)
  split=$(awk -F, -v c="$c" 'NR > 1 && $1 >= 6000 && $1 < 12000 && $c > 1 { n++ } END { print n + 0 }' "$ts")
  heal=$(awk -F, -v c="$c" 'NR > 1 && $1 >= 12000 && $c == 1 { print $1 - 12000; exit }' "$ts")
  echo "seed $s: split in $split samples during the partition; one component ${heal:-never} ticks after the heal${heal:+ ($(awk -v h="$heal" 'BEGIN { printf "%.1f", h / 100 }') periods)}"
  echo "${heal:-never}" >>"$work/heals"
done
never=$(grep -c never "$work/heals")
grep -v never "$work/heals" | sort -n | awk -v n="$never" -v r="$robots" -v sc="$seed_contact" '
  { a[NR] = $1 }
  END {
    if (NR) printf "robots=%d seed_contact=%s: healed in %d of %d seeds; ticks after the heal: median %d, largest %d (%.1f periods)\n", r, sc, NR, NR + n, a[int((NR + 1) / 2)], a[NR], a[NR] / 100
    else printf "robots=%d seed_contact=%s: never healed (%d seeds)\n", r, sc, n
  }'
