# Shared by the multi-process tests. Usage: source lib.sh BIN DOMAIN SRC
set -u
BIN="$1"; DOMAIN="$2"; SRC="$3"
WORK="$(mktemp -d /tmp/swarm-mp.XXXXXX)"
PIDS=()
cleanup() {
  for p in "${PIDS[@]}"; do kill -KILL "$p" 2>/dev/null; done
  # And what a launch script killed above had started: every run folder of
  # a test is in $WORK.
  pkill -KILL -f -- "--out $WORK" 2>/dev/null
  wait 2>/dev/null
  rm -rf "$WORK"
}
trap cleanup EXIT
# On failure, the last lines of every log the run wrote (CI keeps no files).
fail() {
  echo "FAIL: $*" >&2
  find "$WORK" \( -name '*.log' -o -name '*.err' \) 2>/dev/null | sort | while read -r f; do
    echo "--- ${f#"$WORK"/} (last 5 lines)" >&2
    tail -n 5 "$f" >&2
  done
  exit 1
}
# start NAME CMD...: runs in the background, stderr to $WORK/NAME.err
start() {
  local name="$1"; shift
  "$@" 2>"$WORK/$name.err" &
  PIDS+=("$!")
  LAST_PID=$!
}
# wait_pid PID SECONDS: waits for PID to exit (bounded); returns its status
wait_pid() {
  local pid="$1" limit="$2"
  for _ in $(seq $((limit * 10))); do
    kill -0 "$pid" 2>/dev/null || { wait "$pid"; return $?; }
    sleep 0.1
  done
  fail "process $pid still running after ${limit}s"
}
# col FILE NAME: the index (1-based) of column NAME in a CSV header
col() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }
# last_fill RUN: the mean cache fill in the last row of RUN/timeseries.csv
last_fill() { tail -1 "$1/timeseries.csv" | cut -d, -f"$(col "$1/timeseries.csv" mean_cache_fill)"; }
# start_swarm CONFIG OUT [WORLD FLAGS...]: a monitor and a world server on
# $DOMAIN writing to OUT; sets ARGS (the flags every process of the run
# takes; start robots with "${ARGS[@]}"), MON and WORLD.
start_swarm() {
  ARGS=(--config "$1" --out "$2" --domain "$DOMAIN")
  shift 2
  start monitor "$BIN/bin/monitor" "${ARGS[@]}" --quiet; MON=$LAST_PID
  start world "$BIN/bin/world_server" "${ARGS[@]}" "$@"; WORLD=$LAST_PID
}
# four_robots SEED [DEADLINE_MS]: a 4-robot, 30,000-tick run (tau 64,
# deadline 50 ms unless given) with a monitor; sets MON, WORLD, ROBOT3 (robot
# 3's pid), ARGS, EV and WLOG, and returns once robot 3 has reported 5
# evaluations (the faults start there).
four_robots() {
  cat >"$WORK/exp.txtpb" <<CFG
robots: 4
ticks: 30000
seasons: [1]
seed: $1
tau { fixed: 64 }
output { sample_step: 1000 window: 2000 evaluations: "all" }  # re-evaluations too
CFG
  start_swarm "$WORK/exp.txtpb" "$WORK/run" --deadline-ms "${2:-50}"
  for i in 0 1 2; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i; done
  start robot3 "$BIN/bin/robot_node" "${ARGS[@]}" --id 3; ROBOT3=$LAST_PID
  EV="$WORK/run/evaluations.csv"
  WLOG="$WORK/run/world_server.log"
  for _ in $(seq 600); do
    [ -f "$EV" ] && [ "$(awk -F, '$1 == 3' "$EV" | wc -l)" -ge 5 ] && break
    sleep 0.1
  done
  [ "$(awk -F, '$1 == 3' "$EV" | wc -l)" -ge 5 ] || fail "robot 3 never reported"
}
