#!/usr/bin/env bash
# What swarm_inspect costs a live swarm: the distributed swarm (N robot
# processes, default 50) run with no inspector and with `swarm_inspect CMD`
# attached for the whole run, in turn, each repetition in a new order (this
# machine's speed drifts within minutes). Ticks/s is the world's own figure
# (first tick to last). Prints every run, then per command the median of
# its ratios to the runs without, repetition by repetition.
set -uo pipefail
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
root="$(bench_root)"
robots=50; ticks=8000; repeat=3; bin="$root/build"; commands=(robots hz)
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) bench_value "$@"; robots="$2"; shift 2 ;;
    --ticks) bench_value "$@"; ticks="$2"; shift 2 ;;
    --repeat) bench_value "$@"; repeat="$2"; shift 2 ;;
    --bin) bench_value "$@"; bin="$2"; shift 2 ;;
    --commands) bench_value "$@"; IFS=, read -r -a commands <<<"$2"; shift 2 ;;
    --help|-h) echo "usage: $0 [--robots N] [--ticks N] [--repeat K] [--bin BUILD] [--commands robots,hz]"; exit 0 ;;
    *) bench_die 2 "unknown option $1" ;;
  esac
done
bench_work swarm-inspect-cost

# Not called in $(...): the inspector and the launch are this shell's
# children, for the cleanup trap to end.
run() {  # mode (none or a command), repetition: sets tps[mode.repetition], ticks/s
  local mode="$1" k="$2" base inspector=""
  base=$(bench_domain 90)
  local out="$work/$mode.$k"
  if [ "$mode" != none ]; then
    bench_start "$bin/bin/swarm_inspect" "$mode" --domain "$base" >/dev/null 2>"$work/inspect.err"
    inspector=$BENCH_PID
  fi
  bench_launch --bin "$bin" --robots "$robots" --domain "$base" --out "$out" \
      -- --ticks "$ticks" --seasons 2 >/dev/null 2>&1
  if [ -n "$inspector" ]; then bench_stop "$inspector" INT; fi
  tps[$mode.$k]=$(bench_tps "$out")
}

echo "robots=$robots ticks=$ticks repetitions=$repeat commands=${commands[*]}"
declare -A tps
modes=(none "${commands[@]}")
for k in $(seq "$repeat"); do
  # Rotate the order: each mode goes first once every ${#modes[@]} repetitions.
  order=("${modes[@]:$(( (k - 1) % ${#modes[@]} ))}" "${modes[@]:0:$(( (k - 1) % ${#modes[@]} ))}")
  line="run $k:"
  for m in "${order[@]}"; do
    run "$m" "$k"
    line+=" $m ${tps[$m.$k]:-?}"
  done
  echo "$line ticks/s"
done
for c in "${commands[@]}"; do
  ratios=$(for k in $(seq "$repeat"); do bench_ratio "${tps[$c.$k]:-0}" "${tps[none.$k]:-0}"; done)
  echo "swarm_inspect $c: median ratio $(echo "$ratios" | bench_median) of the ticks/s without (ratios ${ratios//$'\n'/ }); medians $(for k in $(seq "$repeat"); do echo "${tps[$c.$k]:-0}"; done | bench_median) vs $(for k in $(seq "$repeat"); do echo "${tps[none.$k]:-0}"; done | bench_median) ticks/s"
done
