# shellcheck shell=bash
# The blocks the bench scripts (bench/*/*.sh) share. Each sources it right
# after its `set` line:
#   # shellcheck source=SCRIPTDIR/../lib.sh
#   . "$(dirname "$0")/../lib.sh"
# It sets no shell option: compare.sh runs under -e, the others without, so
# every function here works both ways. Sourcing it defines functions and
# their state only (and finds the root); the cleanup trap comes with the first bench_work,
# bench_start (bench_run, bench_launch) or bench_on_exit, so the scripts that
# only read run folders have none.

# --- paths, programs, arguments ---------------------------------------------

# Resolved now: BASH_SOURCE may be relative to where the script started.
BENCH_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# bench_root: prints the repository's root (the folder above bench/).
bench_root() { echo "$BENCH_ROOT"; }

# bench_die STATUS MESSAGE...: prints MESSAGE on stderr and exits with STATUS.
bench_die() { local status="$1"; shift; echo "$*" >&2; exit "$status"; }

# bench_need_built BIN PROGRAM...: exits 2 unless every BIN/PROGRAM is built.
bench_need_built() {
  local bin="$1" p; shift
  for p in "$@"; do [ -x "$bin/$p" ] || bench_die 2 "$bin/$p not built (bash scripts/build.sh)"; done
}

# bench_need_command NAME HINT: exits 2 ("NAME not found (HINT)") unless NAME is on the PATH.
bench_need_command() { command -v "$1" >/dev/null || bench_die 2 "$1 not found ($2)"; }

# bench_value "$@": in a flag's case branch, exits 2 unless a value follows the
# flag (without it, `set -u` would stop the script at "$2" with status 127).
bench_value() { [ $# -ge 2 ] || bench_die 2 "$(basename "$0" .sh): $1 needs a value"; }

# bench_positional MIN USAGE "$@": for the scripts that take operands, not
# flags: --help prints USAGE (exit 0); a flag or fewer than MIN operands is an
# error (USAGE on stderr, exit 2).
bench_positional() {
  local min="$1" usage="$2" a; shift 2
  for a in "$@"; do
    case "$a" in
      --help|-h) echo "$usage"; exit 0 ;;
      -?*) bench_die 2 "$(basename "$0" .sh): unknown option $a"$'\n'"$usage" ;;
    esac
  done
  [ $# -ge "$min" ] || bench_die 2 "$usage"
}

# --- the work folder and the processes the script started --------------------

BENCH_PIDS=()     # started by bench_start and not yet waited for: the trap ends them
BENCH_ON_EXIT=()  # bench_on_exit's commands, run by the trap after that
BENCH_WORK=""     # bench_work's folder, removed last
BENCH_TRAPPED=0
BENCH_CLEANED=0

# bench_trap: installs the cleanup trap, once: on exit, and on SIGINT and
# SIGTERM, which it raises again after the cleanup so that whoever started
# the script sees it stopped by the signal.
bench_trap() {
  if [ "$BENCH_TRAPPED" -eq 0 ]; then
    BENCH_TRAPPED=1
    trap bench_cleanup EXIT
    trap 'bench_cleanup; trap - INT; kill -INT $$' INT
    trap 'bench_cleanup; trap - TERM; kill -TERM $$' TERM
  fi
}

# bench_cleanup: ends every process still tracked (SIGTERM, then SIGKILL
# after 20 s), runs the exit steps, removes the work folder; runs once.
bench_cleanup() {
  [ "$BENCH_CLEANED" -eq 1 ] && return 0
  BENCH_CLEANED=1
  local pid step
  for pid in "${BENCH_PIDS[@]}"; do kill -TERM "$pid" 2>/dev/null || true; done
  # 20 s: swarm_launch.sh gives its own processes 10 s before it kills them.
  bench_reap 20 "${BENCH_PIDS[@]}"
  BENCH_PIDS=()
  for step in "${BENCH_ON_EXIT[@]}"; do eval "$step" || true; done
  if [ -n "$BENCH_WORK" ]; then rm -rf "$BENCH_WORK"; fi
  return 0
}

# bench_reap SECONDS PID...: waits up to SECONDS for the PIDs to exit, then
# kills what is left (SIGKILL) and reaps them all.
bench_reap() {
  local limit="$1" pid alive; shift
  for _ in $(seq $((limit * 10))); do
    alive=0
    for pid in "$@"; do if kill -0 "$pid" 2>/dev/null; then alive=1; fi; done
    [ "$alive" -eq 0 ] && break
    sleep 0.1
  done
  for pid in "$@"; do
    kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true
  done
}

# bench_work NAME: makes the work folder /tmp/NAME.XXXXXX, sets $work to it;
# the cleanup trap removes it.
bench_work() {
  bench_trap
  work="$(mktemp -d "/tmp/$1.XXXXXX")" || bench_die 1 "cannot make a work folder in /tmp"
  BENCH_WORK="$work"
}

# bench_on_exit CMD [ARG...]: one more step for the cleanup trap, after the
# processes are ended (a network namespace or containers they used).
bench_on_exit() {
  bench_trap
  local step
  printf -v step '%q ' "$@"
  BENCH_ON_EXIT+=("$step")
}

# bench_start CMD...: runs CMD in the background (stdin /dev/null), its PID in
# $BENCH_PID; the cleanup trap ends it unless bench_wait or bench_stop did.
# Call it in the script's shell, not in $(...): a subshell's list is lost.
bench_start() {
  bench_trap
  "$@" &
  BENCH_PID=$!
  BENCH_PIDS+=("$BENCH_PID")
}

# bench_forget PID: PID is no longer the cleanup trap's to end.
bench_forget() {
  local p kept=()
  for p in "${BENCH_PIDS[@]}"; do [ "$p" = "$1" ] || kept+=("$p"); done
  BENCH_PIDS=("${kept[@]}")
}

# bench_wait PID: waits for PID (started by bench_start); returns its status.
bench_wait() {
  local status=0
  wait "$1" || status=$?
  bench_forget "$1"
  return "$status"
}

# bench_stop PID [SIGNAL]: sends SIGNAL (TERM) to PID and reaps it (SIGKILL
# after 10 s).
bench_stop() {
  kill -"${2:-TERM}" "$1" 2>/dev/null || true
  bench_reap 10 "$1"
  bench_forget "$1"
}

# bench_run CMD...: runs CMD to its end, in the background and waited for, so
# that a signal to the script ends it at once (bash holds a trap back until a
# foreground command returns); returns CMD's status.
bench_run() { bench_start "$@"; bench_wait "$BENCH_PID"; }

# --- the swarm through launch/swarm_launch.sh, and its figures ---------------

# bench_domain SPAN: prints a random even DDS domain id in [20, 20 + 2 SPAN)
# (the radio takes the id above): a run of its own, not joined by a swarm
# left running elsewhere on the machine.
bench_domain() { echo $(( (RANDOM % $1) * 2 + 20 )); }

# bench_launch ARG...: bench_run of launch/swarm_launch.sh ARG...; returns its status.
bench_launch() { bench_run "$(bench_root)/launch/swarm_launch.sh" "$@"; }

# bench_world_end OUT: the world's end line in run folder OUT ("N ticks in T s
# (R ticks/s), deadlines missed ..."); nothing if the run did not end.
bench_world_end() { grep "ticks in" "$1/logs/world_server.stderr" | tail -1; }

# bench_tps OUT: the run's lockstep ticks/s from tick 0, as the world's end line gives it.
bench_tps() { bench_world_end "$1" | grep -o '([0-9]* ticks/s)' | grep -o '[0-9]*'; }

# bench_startup OUT: the start-up (launch to tick 0) as the world logs it, e.g. "8.2s".
bench_startup() { grep -o "robots after [0-9.]*s" "$1/world_server.log" | grep -o "[0-9.]*s$"; }

# bench_windows LOG: from the world's progress lines in LOG ("[date time]
# [world_server] [info] tick N/M ...", every 10 s), one line per interval
# between two of them: its start and end (epoch seconds) and its ticks/s.
bench_windows() {
  grep ' ticks/s ' "$1" | awk '{ split($2, t, "[:.\\]]"); cmd = "date -d \"" substr($1, 2) " " t[1] ":" t[2] ":" t[3] "\" +%s"; cmd | getline s; close(cmd);
    s += ("0." t[4]) + 0; split($6, k, "/"); if (n++ > 0 && s > ps) printf "%.3f %.3f %.1f\n", ps, s, (k[1] - pk) / (s - ps); ps = s; pk = k[1] }'
}

# --- figures and tables ------------------------------------------------------

# bench_median: the median of the numbers on stdin, one a line (of an even
# count the lower middle one); "?" when there are none.
bench_median() { sort -n | awk '{a[NR]=$1} END {if (NR) print a[int((NR+1)/2)]; else print "?"}'; }

# bench_ratio A B [DECIMALS]: prints A / B with DECIMALS (default 3) decimals;
# nothing when B is not above 0, so that a median leaves that pair out.
bench_ratio() {
  awk -v a="$1" -v b="$2" -v d="${3:-3}" 'BEGIN { if (b > 0) printf "%." d "f\n", a / b }'
}

# bench_col FILE NAME: the index (from 1) of column NAME in CSV FILE's header.
bench_col() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }

# bench_complete RUN: true when run folder RUN ran to its end (summary.json).
bench_complete() { grep -q '"complete": true' "$1/summary.json" 2>/dev/null; }

# bench_awk_isort: prints an awk function isort(a, n) that sorts a[1..n]
# numerically in place (Debian's awk, mawk, has no asort).
bench_awk_isort() {
  echo 'function isort(a, n,   i, j, x) { for (i = 2; i <= n; i++) { x = a[i]; for (j = i - 1; j >= 1 && a[j] > x; j--) a[j + 1] = a[j]; a[j + 1] = x } }'
}

# bench_table_head COLUMN...: prints a Markdown table's header and rule; a
# COLUMN written with a trailing ":" is right-aligned (a number), as "---:"
# in the rule says, and shown without it.
bench_table_head() {
  local c head="|" rule="|"
  for c in "$@"; do
    if [ "${c%:}" != "$c" ]; then head+=" ${c%:} |"; rule+="---:|"; else head+=" $c |"; rule+="---|"; fi
  done
  echo "$head"
  echo "$rule"
}
