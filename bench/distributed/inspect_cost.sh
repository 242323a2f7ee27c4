#!/usr/bin/env bash
# What swarm_inspect costs a live swarm: the distributed swarm (N robot
# processes, default 50) run with no inspector and with `swarm_inspect CMD`
# attached for the whole run, in turn, each repetition in a new order (this
# machine's speed drifts within minutes). Ticks/s is the world's own figure
# (first tick to last). Prints every run, then per command the median of
# its ratios to the runs without, repetition by repetition.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
robots=50; ticks=8000; repeat=3; bin="$root/build"; commands=(robots hz)
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) robots="$2"; shift 2 ;;
    --ticks) ticks="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    --commands) IFS=, read -r -a commands <<<"$2"; shift 2 ;;
    --help|-h) echo "usage: $0 [--robots N] [--ticks N] [--repeat K] [--bin BUILD] [--commands robots,hz]"; exit 0 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
work="$(mktemp -d /tmp/swarm-inspect-cost.XXXXXX)"
INSPECTOR=""
trap '[ -n "$INSPECTOR" ] && kill "$INSPECTOR" 2>/dev/null; rm -rf "$work"' EXIT
median() { sort -n | awk '{a[NR]=$1} END {if (NR) print a[int((NR+1)/2)]; else print "?"}'; }

run() {  # mode (none or a command), repetition: prints ticks/s
  local mode="$1" k="$2" base=$(( (RANDOM % 90) * 2 + 20 ))
  local out="$work/$mode.$k"
  if [ "$mode" != none ]; then
    "$bin/bin/swarm_inspect" "$mode" --domain "$base" >/dev/null 2>"$work/inspect.err" &
    INSPECTOR=$!
  fi
  "$root/launch/swarm_launch.sh" --bin "$bin" --robots "$robots" --domain "$base" --out "$out" \
      -- --ticks "$ticks" --seasons 2 >/dev/null 2>&1
  if [ -n "$INSPECTOR" ]; then
    kill -INT "$INSPECTOR"; wait "$INSPECTOR" 2>/dev/null; INSPECTOR=""
  fi
  grep "ticks in" "$out/logs/world_server.stderr" | tail -1 | grep -o '([0-9]* ticks/s)' | grep -o '[0-9]*'
}

echo "robots=$robots ticks=$ticks repetitions=$repeat commands=${commands[*]}"
declare -A tps
modes=(none "${commands[@]}")
for k in $(seq "$repeat"); do
  # Rotate the order: each mode goes first once every ${#modes[@]} repetitions.
  order=("${modes[@]:$(( (k - 1) % ${#modes[@]} ))}" "${modes[@]:0:$(( (k - 1) % ${#modes[@]} ))}")
  line="run $k:"
  for m in "${order[@]}"; do
    tps[$m.$k]=$(run "$m" "$k")
    line+=" $m ${tps[$m.$k]:-?}"
  done
  echo "$line ticks/s"
done
for c in "${commands[@]}"; do
  ratios=$(for k in $(seq "$repeat"); do
    awk -v a="${tps[$c.$k]:-0}" -v b="${tps[none.$k]:-0}" 'BEGIN { if (b > 0) printf "%.3f\n", a / b }'
  done)
  echo "swarm_inspect $c: median ratio $(echo "$ratios" | median) of the ticks/s without (ratios $(echo $ratios)); medians $(for k in $(seq "$repeat"); do echo "${tps[$c.$k]:-0}"; done | median) vs $(for k in $(seq "$repeat"); do echo "${tps[none.$k]:-0}"; done | median) ticks/s"
done
