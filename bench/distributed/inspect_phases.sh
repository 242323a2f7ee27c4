#!/usr/bin/env bash
# What swarm_inspect costs a live swarm, within one run: one long run of the
# distributed swarm (N robot processes, default 50), with `swarm_inspect CMD`
# attached and detached in turn for phases of P seconds (default 30). The
# world logs its tick every 10 s; each 10 s window wholly inside a phase
# counts for that phase. Comparing windows of one run leaves out what
# differs between runs (discovery, placement); the machine's drift within
# the run is spread over both sides by the alternation. Prints the window
# rates of every phase, then the medians and their ratio. CMD may carry the
# command's own options: --command "hz --duty 1".
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
robots=50; phases=8; phase_s=30; bin="$root/build"; cmd=robots
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) robots="$2"; shift 2 ;;
    --phases) phases="$2"; shift 2 ;;
    --phase-seconds) phase_s="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    --command) cmd="$2"; shift 2 ;;
    --help|-h) echo "usage: $0 [--robots N] [--phases K] [--phase-seconds P] [--bin BUILD] [--command robots]"; exit 0 ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
work="$(mktemp -d /tmp/swarm-inspect-phases.XXXXXX)"
LAUNCH=""; INSPECTOR=""
cleanup() {
  [ -n "$INSPECTOR" ] && kill -INT "$INSPECTOR" 2>/dev/null
  [ -n "$LAUNCH" ] && kill -TERM "$LAUNCH" 2>/dev/null && wait "$LAUNCH" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
median() { sort -n | awk '{a[NR]=$1} END {if (NR) print a[int((NR+1)/2)]; else print "?"}'; }
domain=$(( (RANDOM % 90) * 2 + 20 ))
"$root/launch/swarm_launch.sh" --bin "$bin" --robots "$robots" --domain "$domain" --out "$work/run" \
    -- --ticks 100000000 --seasons 2 >/dev/null 2>&1 &
LAUNCH=$!
log="$work/run/world_server.log"
for _ in $(seq 300); do grep -q "starting with" "$log" 2>/dev/null && break; sleep 1; done
grep -q "starting with" "$log" 2>/dev/null || { echo "the swarm did not start" >&2; exit 1; }
echo "robots=$robots phases=$phases of ${phase_s}s, command $cmd, domain $domain"
: >"$work/phases"
for k in $(seq "$phases"); do
  mode=none; [ $((k % 2)) = 0 ] && mode=attached
  start=$(date +%s.%N)
  if [ "$mode" != none ]; then
    # shellcheck disable=SC2086  # $cmd: the command and its options
    "$bin/bin/swarm_inspect" $cmd --domain "$domain" >/dev/null 2>&1 &
    INSPECTOR=$!
  fi
  sleep "$phase_s"  # the phase itself: time passing with or without the inspector
  if [ -n "$INSPECTOR" ]; then kill -INT "$INSPECTOR"; wait "$INSPECTOR" 2>/dev/null; INSPECTOR=""; fi
  echo "$mode $start $(date +%s.%N)" >>"$work/phases"
done
# Window rates from the world's progress lines, each given to the phase that
# holds it whole.
grep ' ticks/s ' "$log" | awk '{ split($2, t, "[:.\\]]"); cmd = "date -d \"" substr($1, 2) " " t[1] ":" t[2] ":" t[3] "\" +%s"; cmd | getline s; close(cmd);
  s += ("0." t[4]) + 0; split($6, k, "/"); if (n++ > 0) printf "%.3f %.3f %.1f\n", ps, s, (k[1] - pk) / (s - ps); ps = s; pk = k[1] }' >"$work/windows"
awk 'NR == FNR { m[NR] = $1; a[NR] = $2; b[NR] = $3; n = NR; next }
     { for (i = 1; i <= n; i++) if ($1 >= a[i] && $2 <= b[i]) print m[i], $3 }' "$work/phases" "$work/windows" >"$work/rated"
for m in none attached; do
  echo "$m: $(awk -v m="$m" '$1 == m { printf "%.0f ", $2 }' "$work/rated")"
done
on=$(awk '$1 == "attached" { print $2 }' "$work/rated" | median)
off=$(awk '$1 == "none" { print $2 }' "$work/rated" | median)
awk -v a="$on" -v b="$off" -v c="$cmd" 'BEGIN { printf "swarm_inspect %s: median %.0f ticks/s attached, %.0f without: ratio %.3f\n", c, a, b, (b > 0 ? a / b : 0) }'
