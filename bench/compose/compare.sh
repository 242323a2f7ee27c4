#!/usr/bin/env bash
# The same swarm started two ways, one after the other: by
# launch/swarm_launch.sh (processes) and by docker/compose.sh (containers,
# robots scaled by compose, taking free ids). For each: start-up, from the
# launch command to the world's tick 0 (its "starting with N of N robots"
# log line), and the lockstep's ticks/s from tick 0 (its end line).
#   bash bench/compose/compare.sh [--robots 50] [--ticks 4000] [--rounds 1]
# Needs build/ (scripts/build.sh) and the image (docker/build-image.sh).
set -euo pipefail
# (--help prints lines 2-9 above: keep the help text there.)
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
root="$(bench_root)"
robots=50; ticks=4000; rounds=1
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) bench_value "$@"; robots="$2"; shift 2 ;;
    --ticks) bench_value "$@"; ticks="$2"; shift 2 ;;
    --rounds) bench_value "$@"; rounds="$2"; shift 2 ;;
    --help|-h) sed -n '2,9p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) bench_die 2 "compare: unknown option $1" ;;
  esac
done
project="swarmcompare$$"
compose_down() { "$root/docker/compose.sh" -p "$project" down --timeout 5 >/dev/null 2>&1; }
bench_work swarm-compare
bench_on_exit compose_down

# report NAME LAUNCH_EPOCH WORLD_LOG: prints start-up and ticks/s
report() {
  local name="$1" t0="$2" log="$3" start_line end_line t1
  start_line="$(grep -m1 'starting with' "$log")"
  end_line="$(grep -m1 'ticks in' "$log")"
  t1="$(date -d "$(echo "$start_line" | sed -E 's/^\[([^]]*)\].*/\1/')" +%s.%N)"
  printf '%-8s start-up %6.1f s  %s  | %s\n' "$name" "$(echo "$t1 - $t0" | bc)" \
    "$(echo "$start_line" | grep -o 'starting with.*')" "$(echo "$end_line" | grep -o '[0-9]* ticks in.*ticks/s)')"
}

for r in $(seq "$rounds"); do
  out="$work/script-$r"
  t0="$(date +%s.%N)"
  bench_launch --robots "$robots" --out "$out" -- --ticks "$ticks" >/dev/null 2>&1
  report script "$t0" "$out/world_server.log"

  out="$work/compose-$r"
  mkdir -p "$out"
  [ "$(id -u)" -eq 0 ] && chown 1000:1000 "$out"
  t0="$(date +%s.%N)"
  bench_run env SWARM_OUT="$out" SWARM_ROBOTS="$robots" SWARM_TICKS="$ticks" SWARM_DOMAIN="$(bench_domain 100)" \
    "$root/docker/compose.sh" -p "$project" up --scale robot="$robots" --exit-code-from world >"$work/up-$r.log" 2>&1
  report compose "$t0" "$out/world_server.log"
  compose_down
done
