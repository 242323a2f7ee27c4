# Shared by the multi-process tests. Usage: source lib.sh BIN DOMAIN SRC
set -u
BIN="$1"; DOMAIN="$2"; SRC="$3"
WORK="$(mktemp -d /tmp/swarm-mp.XXXXXX)"
PIDS=()
cleanup() {
  for p in "${PIDS[@]}"; do kill -KILL "$p" 2>/dev/null; done
  wait 2>/dev/null
  rm -rf "$WORK"
}
trap cleanup EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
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
