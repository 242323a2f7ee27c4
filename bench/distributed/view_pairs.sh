#!/usr/bin/env bash
# What the world's view topic (swarm_view, issue 30) costs the distributed
# swarm when nobody watches: K pairs of runs in turn, the world publishing
# the arena at --view-hz HZ (default 10, the default of world_server) and
# not at all (--view-hz 0). Prints each pair's lockstep ticks/s from tick 0
# and their ratio, then the medians. What a watcher reading the topic costs
# is bench/distributed/inspect_phases.sh --command "echo swarm_view".
set -uo pipefail
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
robots=50; ticks=8000; pairs=3; hz=10; bin="$(bench_root)/build"
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) bench_value "$@"; robots="$2"; shift 2 ;;
    --ticks) bench_value "$@"; ticks="$2"; shift 2 ;;
    --pairs) bench_value "$@"; pairs="$2"; shift 2 ;;
    --view-hz) bench_value "$@"; hz="$2"; shift 2 ;;
    --bin) bench_value "$@"; bin="$2"; shift 2 ;;
    --help|-h) echo "usage: $0 [--robots N] [--ticks T] [--pairs K] [--view-hz HZ] [--bin BUILD]"; exit 0 ;;
    *) bench_die 2 "unknown option $1" ;;
  esac
done
bench_need_built "$bin/bin" world_server robot_node monitor
bench_work swarm-view-pairs
echo "robots=$robots ticks=$ticks pairs=$pairs: --view-hz $hz against 0, in turn"
with=() without=() ratios=()
for k in $(seq "$pairs"); do
  for rate in "$hz" 0; do
    out="$work/run-$k-$rate"
    bench_launch --bin "$bin" --robots "$robots" --domain "$(bench_domain 90)" --out "$out" --view-hz "$rate" \
        -- --ticks "$ticks" >/dev/null 2>&1 || echo "pair $k, --view-hz $rate: the run failed ($out)" >&2
  done
  a=$(bench_tps "$work/run-$k-$hz"); b=$(bench_tps "$work/run-$k-0")
  r=$(bench_ratio "${a:-0}" "${b:-0}")
  echo "pair $k: ${a:-?} ticks/s with the view at $hz Hz, ${b:-?} without: ratio ${r:-?}"
  with+=("${a:-0}"); without+=("${b:-0}"); [ -n "$r" ] && ratios+=("$r")
done
echo "median: $(printf '%s\n' "${with[@]}" | bench_median) ticks/s with the view, $(printf '%s\n' "${without[@]}" | bench_median) without;" \
     "ratio median $(printf '%s\n' "${ratios[@]}" | bench_median) (pairs: ${ratios[*]})"
