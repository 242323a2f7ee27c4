#!/usr/bin/env bash
# The robustness grid over DDS (docs/robustness.md): the 52-process swarm
# (world, monitor, N robots) through launch/swarm_launch.sh, one run at a
# time, each in a network namespace of its own when root (--netns). Cells:
#   lossNN    Cyclone drops NN% of every robot's gossip packets on the wire
#             (--radio-loss, Internal/Test/XmitLossiness; the body is lossless)
#   burstNN   the experiment's bursty loss (launch/scenarios/robustness/
#             season1-burstNN.txtpb), FaultyRadio around each DdsRadio
#   crashK    K robots killed at 40% of the run, restarted at 70%
#   crashK-dead  the same, never restarted
# Runs go to OUT/<cell>/tau-adaptive/seed-S/ (the layout of swarm_sweep, so
# bench/robustness/grid_table.sh and crash_table.sh read them). Resumable:
# a complete run is skipped, any other is run again from the start.
set -uo pipefail
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
root="$(bench_root)"
usage() {
  echo "usage: $0 --out DIR [--robots N] [--ticks T] [--seeds 'S...'] [--cells 'loss00 loss50 burst50 crash10 ...'] [--bin BUILD]" >&2
  exit 2
}
out=""; robots=50; ticks=100000; seeds="1"; cells="loss00 loss10 loss20 loss30 loss50 loss70 loss90"; bin="$root/build"
while [ $# -gt 0 ]; do
  case "$1" in
    --out) bench_value "$@"; out="$2"; shift 2 ;;
    --robots) bench_value "$@"; robots="$2"; shift 2 ;;
    --ticks) bench_value "$@"; ticks="$2"; shift 2 ;;
    --seeds) bench_value "$@"; seeds="$2"; shift 2 ;;
    --cells) bench_value "$@"; cells="$2"; shift 2 ;;
    --bin) bench_value "$@"; bin="$2"; shift 2 ;;
    --help|-h) usage ;;
    *) echo "dds_grid: unknown option $1" >&2; usage ;;
  esac
done
[ -n "$out" ] || usage
netns=(); [ "$(id -u)" -eq 0 ] && netns=(--netns)
mkdir -p "$out"
total=0; for _ in $cells; do for _ in $seeds; do total=$((total + 1)); done; done
k=0
for cell in $cells; do
  config="$root/launch/scenarios/robustness/season1-loss00.txtpb"; loss=0
  case "$cell" in
    loss[0-9][0-9]) loss=$(( 10#${cell#loss} * 10 )) ;;
    burst[0-9][0-9]) config="$root/launch/scenarios/robustness/season1-$cell.txtpb" ;;
    crash[0-9]*)
      n=${cell#crash}; n=${n%-dead}
      config="$out/$cell.txtpb"
      restart=" restart_tick: $((ticks * 7 / 10))"; [ "${cell%-dead}" != "$cell" ] && restart=""
      printf 'name: "season1-%s"\nseasons: [1]\ncrash { robots: %d at_tick: %d%s }\n' \
          "$cell" "$n" $((ticks * 4 / 10)) "$restart" >"$config" ;;
    *) echo "dds_grid: unknown cell $cell" >&2; exit 2 ;;
  esac
  [ -f "$config" ] || { echo "dds_grid: no $config" >&2; exit 2; }
  for seed in $seeds; do
    k=$((k + 1))
    run="$out/$cell/tau-adaptive/seed-$seed"
    if bench_complete "$run"; then
      echo "[$k/$total] $cell seed $seed: complete (skipped)" >&2; continue
    fi
    mkdir -p "$run"
    log="$out/$cell/seed-$seed.launch.log"  # beside the run: --force empties the run folder
    t0=$(date +%s)
    bench_launch --bin "$bin" --robots "$robots" --out "$run" --force "${netns[@]}" \
        --radio-loss "$loss" --start-timeout 300 \
        -- --config "$config" --ticks "$ticks" --seed "$seed" >"$log" 2>&1
    rc=$?
    echo "[$k/$total] $cell seed $seed: exit $rc in $(( $(date +%s) - t0 )) s; $(tail -n 1 "$log")" >&2
  done
done
