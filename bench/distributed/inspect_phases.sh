#!/usr/bin/env bash
# What swarm_inspect costs a live swarm, within one run: one long run of the
# distributed swarm (N robot processes, default 50), with `swarm_inspect CMD`
# attached and detached in turn for phases of P seconds (default 30). The
# world logs its tick every 10 s; each 10 s window wholly inside a phase
# counts for that phase. Comparing windows of one run leaves out what
# differs between runs (discovery, placement); the machine's drift within
# the run is spread over both sides by the alternation. Prints the window
# rates of every phase, then the medians and their ratio. CMD may carry the
# command's own options: --command "hz --duty 1". With --against CMD2 the
# other phases run `swarm_inspect CMD2` instead of nothing: what CMD costs
# beyond another watcher's joining (its participant's discovery), e.g.
# --command "echo swarm_view" --against "echo swarm_lockstep".
set -uo pipefail
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
root="$(bench_root)"
robots=50; phases=8; phase_s=30; bin="$root/build"; cmd=robots; against=
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) bench_value "$@"; robots="$2"; shift 2 ;;
    --phases) bench_value "$@"; phases="$2"; shift 2 ;;
    --phase-seconds) bench_value "$@"; phase_s="$2"; shift 2 ;;
    --bin) bench_value "$@"; bin="$2"; shift 2 ;;
    --command) bench_value "$@"; cmd="$2"; shift 2 ;;
    --against) bench_value "$@"; against="$2"; shift 2 ;;
    --help|-h) echo "usage: $0 [--robots N] [--phases K] [--phase-seconds P] [--bin BUILD] [--command robots] [--against CMD2]"; exit 0 ;;
    *) bench_die 2 "unknown option $1" ;;
  esac
done
bench_work swarm-inspect-phases
domain=$(bench_domain 90)
# The run outlasts the phases; the cleanup trap stops it (SIGTERM: the launch
# script then stops its processes).
bench_start "$root/launch/swarm_launch.sh" --bin "$bin" --robots "$robots" --domain "$domain" --out "$work/run" \
    -- --ticks 100000000 --seasons 2 >/dev/null 2>&1
log="$work/run/world_server.log"
for _ in $(seq 300); do grep -q "starting with" "$log" 2>/dev/null && break; sleep 1; done
grep -q "starting with" "$log" 2>/dev/null || { echo "the swarm did not start" >&2; exit 1; }
echo "robots=$robots phases=$phases of ${phase_s}s, command $cmd, against ${against:-nothing}, domain $domain"
: >"$work/phases"
for k in $(seq "$phases"); do
  mode=none; [ $((k % 2)) = 0 ] && mode=attached
  start=$(date +%s.%N)
  inspector=""
  run=$cmd; [ "$mode" = none ] && run=$against
  if [ -n "$run" ]; then
    # shellcheck disable=SC2086  # $run: the command and its options
    bench_start "$bin/bin/swarm_inspect" $run --domain "$domain" >/dev/null 2>&1
    inspector=$BENCH_PID
  fi
  # The phase itself: time passing with or without the inspector (a job, so
  # that a signal to the script does not wait for the phase's end).
  bench_run sleep "$phase_s"
  if [ -n "$inspector" ]; then bench_stop "$inspector" INT; fi
  echo "$mode $start $(date +%s.%N)" >>"$work/phases"
done
# Window rates from the world's progress lines, each given to the phase that
# holds it whole.
bench_windows "$log" >"$work/windows"
awk 'NR == FNR { m[NR] = $1; a[NR] = $2; b[NR] = $3; n = NR; next }
     { for (i = 1; i <= n; i++) if ($1 >= a[i] && $2 <= b[i]) print m[i], $3 }' "$work/phases" "$work/windows" >"$work/rated"
for m in none attached; do
  echo "$m: $(awk -v m="$m" '$1 == m { printf "%.0f ", $2 }' "$work/rated")"
done
on=$(awk '$1 == "attached" { print $2 }' "$work/rated" | bench_median)
off=$(awk '$1 == "none" { print $2 }' "$work/rated" | bench_median)
awk -v a="$on" -v b="$off" -v c="$cmd" -v w="${against:-nothing}" 'BEGIN { printf "swarm_inspect %s: median %.0f ticks/s attached, %.0f with %s: ratio %.3f\n", c, a, b, w, (b > 0 ? a / b : 0) }'
