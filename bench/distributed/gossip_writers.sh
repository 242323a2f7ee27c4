#!/usr/bin/env bash
# How the robots address their gossip (robot_node --gossip-writers), side by
# side: each repetition runs the same swarm once per mode, in turn, so that
# the machine's mood falls on all of them alike. Per run: start-up (launch to
# tick 0, as the world says), ticks/s from tick 0, gossip messages sent and
# received, gossip writers made and evicted (summed over the robots' final
# lines), and the discovery they took. Then the medians per mode, and each
# mode's ticks/s and start-up over the first mode's, pair by pair. The mode
# `secure` is the default addressing with DDS Security (swarm_launch.sh
# --secure): its cost, side by side.
set -uo pipefail
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
root="$(bench_root)"
robots=50; ticks=8000; repeat=3; bin="$root/build"; modes="all groups:20 groups:10"; launch=(); extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) bench_value "$@"; robots="$2"; shift 2 ;;
    --ticks) bench_value "$@"; ticks="$2"; shift 2 ;;
    --repeat) bench_value "$@"; repeat="$2"; shift 2 ;;
    --bin) bench_value "$@"; bin="$2"; shift 2 ;;
    --modes) bench_value "$@"; modes="$2"; shift 2 ;;
    --netns) launch+=(--netns); shift ;;
    --help|-h) echo "usage: $0 [--robots N] [--ticks N] [--repeat K] [--bin BUILD] [--modes 'all cache groups:G secure ...'] [--netns] [-- experiment flags]"; exit 0 ;;
    --) shift; extra=("$@"); break ;;
    *) bench_die 2 "unknown option $1" ;;
  esac
done
for m in $modes; do
  case "$m" in all|cache|groups:[1-9]*|secure) ;; *) bench_die 2 "unknown mode $m (all, cache, groups:G, secure)" ;; esac
done
bench_work swarm-writers
# Sums field $2 (a word before which a number stands) over the robots' final radio lines.
radio_sum() { cat "$1"/robots/robot-*.log 2>/dev/null | grep 'radio: .* sent, ' |
  grep -o "[0-9]* $2" | awk '{s += $1} END {print s + 0}'; }

echo "robots=$robots ticks=$ticks repetitions=$repeat modes: $modes"
declare -A tps start
for k in $(seq "$repeat"); do
  for m in $modes; do
    base=$(bench_domain 100)
    out="$work/$m.$k"
    if [ "$m" = secure ]; then
      how=(--secure)
    else
      how=(--gossip-writers "${m%%:*}")
      [ "${m#groups:}" != "$m" ] && how+=(--gossip-groups "${m#groups:}")
    fi
    bench_launch --bin "$bin" --robots "$robots" --domain "$base" --out "$out" \
        "${how[@]}" "${launch[@]}" -- --ticks "$ticks" --seasons 2 "${extra[@]}" >/dev/null 2>&1
    rc=$?
    t=$(bench_tps "$out")
    s=$(bench_startup "$out")
    disc=$(cat "$out"/robots/robot-*.log 2>/dev/null | grep -o 'known ([0-9]* expected) after [0-9.]* s' |
      grep -o '[0-9.]* s$' | grep -o '[0-9.]*' | bench_median)
    echo "run $k $m: ${t:-?} ticks/s, start ${s:-?} (median robot's discovery ${disc} s);" \
         "gossip $(radio_sum "$out" sent) sent, $(radio_sum "$out" received) received;" \
         "writers $(radio_sum "$out" 'writers made') made, $(radio_sum "$out" evicted) evicted; launch exit $rc"
    tps[$m.$k]="${t:-0}"; start[$m.$k]="${s%s}"
  done
done
first="${modes%% *}"
for m in $modes; do
  line="median $m: $(for k in $(seq "$repeat"); do echo "${tps[$m.$k]}"; done | bench_median) ticks/s, start-up"
  line+=" $(for k in $(seq "$repeat"); do echo "${start[$m.$k]}"; done | bench_median) s"
  if [ "$m" != "$first" ]; then
    r=$(for k in $(seq "$repeat"); do bench_ratio "${tps[$m.$k]}" "${tps[$first.$k]}"; done | bench_median)
    q=$(for k in $(seq "$repeat"); do bench_ratio "${start[$m.$k]}" "${start[$first.$k]}"; done | bench_median)
    line+="; over $first pair by pair: ticks/s $r, start-up $q"
  fi
  echo "$line"
done
