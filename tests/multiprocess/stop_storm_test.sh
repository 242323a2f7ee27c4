# Stops of a 10-robot swarm by SIGTERM, the four ways a user or a
# supervisor stops one (issue 33): the robots first, then the world and the
# monitor; every process at once; during discovery (at once, as soon as the
# robots have their ids); and while the robots write a checkpoint at every
# evaluation's end. Every process must end by itself (130, or 0 where the
# world's last status came first) within its bound, and no sanitizer may
# have said anything: the suite runs this under AddressSanitizer too.
# STOPS (default 4: one of each) sets how many: docs/robustness.md
# ("Stops") has 50 under each sanitizer.
source "$(dirname "$0")/lib.sh" "$@"
STOPS="${STOPS:-4}"
cat >"$WORK/exp.txtpb" <<CFG
robots: 10
ticks: 100000000
seasons: [1]
seed: 8
tau { fixed: 64 }
output { sample_step: 1000 window: 2000 evaluations: "all" }
CFG
TSAN_REPORTS=0
WAYS=("robots first" "all at once" "during discovery" "during a checkpoint")
# ended NAME PID: the process stopped as asked, and quietly: no report of
# AddressSanitizer, UndefinedBehaviorSanitizer or glibc's heap checks, and
# no ThreadSanitizer report that involves our code (those within Debian's
# uninstrumented libddsc are not ours to judge: tests/sanitizers/tsan_ours.awk).
ended() {
  wait_pid "$2" 60; local rc=$?
  [ "$rc" = 130 ] || [ "$rc" = 0 ] || fail "stop $s (${WAYS[$way]}): $1 exited $rc"
  local bad='AddressSanitizer|LeakSanitizer|runtime error:|malloc\(\)|double free|corrupted'
  ! grep -E -q "$bad" "$WORK/$1.err" || fail "stop $s (${WAYS[$way]}): $1: $(grep -E -m 3 "$bad" "$WORK/$1.err")"
  local tsan
  TSAN_REPORTS=$((TSAN_REPORTS + $(grep -c '^WARNING: ThreadSanitizer' "$WORK/$1.err")))
  tsan=$(awk -f "$SRC/tests/sanitizers/tsan_ours.awk" "$WORK/$1.err")
  if [ "$tsan" != 0 ]; then
    awk -v show=1 -f "$SRC/tests/sanitizers/tsan_ours.awk" "$WORK/$1.err" 2>&1 >/dev/null | head -n 150 >&2
    fail "stop $s (${WAYS[$way]}): $1: $tsan ThreadSanitizer reports in our code (above)"
  fi
}
for s in $(seq "$STOPS"); do
  way=$(((s - 1) % 4))
  run="$WORK/run$s"
  ARGS=(--config "$WORK/exp.txtpb" --out "$run" --domain "$DOMAIN")
  start "s$s-monitor" "$BIN/bin/monitor" "${ARGS[@]}" --quiet; MON=$LAST_PID
  start "s$s-world" "$BIN/bin/world_server" "${ARGS[@]}" --quiet --deadline-ms 50; WORLD=$LAST_PID
  ROBOTS=()
  every=()
  [ "$way" = 3 ] && every=(--checkpoint-every 1)
  for i in $(seq 0 9); do
    start "s$s-robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id "$i" "${every[@]}"
    ROBOTS+=("$LAST_PID")
  done
  if [ "$way" = 2 ]; then
    # Discovering: every robot has its id (its log opens at the join) and
    # the world has not started (it waits for all to be ready).
    logs() { find "$run/robots" -name 'robot-*.log' 2>/dev/null | wc -l; }
    for _ in $(seq 1200); do [ "$(logs)" = 10 ] && break; sleep 0.05; done
    [ "$(logs)" = 10 ] || fail "stop $s (${WAYS[$way]}): not every robot joined within 60 s"
  else
    # Running: every robot has reported.
    for _ in $(seq 1200); do
      [ "$(awk -F, 'NR > 1 { print $1 }' "$run/evaluations.csv" 2>/dev/null | sort -u | wc -l)" = 10 ] && break
      sleep 0.1
    done
    [ "$(awk -F, 'NR > 1 { print $1 }' "$run/evaluations.csv" 2>/dev/null | sort -u | wc -l)" = 10 ] ||
      fail "stop $s (${WAYS[$way]}): not every robot reported within 120 s"
  fi
  if [ "$way" = 0 ]; then
    kill -TERM "${ROBOTS[@]}"
    for i in $(seq 0 9); do ended "s$s-robot$i" "${ROBOTS[$i]}"; done
    kill -TERM "$WORLD" "$MON"
  else
    kill -TERM "${ROBOTS[@]}" "$WORLD" "$MON"
    for i in $(seq 0 9); do ended "s$s-robot$i" "${ROBOTS[$i]}"; done
  fi
  ended "s$s-world" "$WORLD"
  ended "s$s-monitor" "$MON"
  if [ "$way" != 2 ]; then
    for i in $(seq 0 9); do
      [ -s "$run/robots/robot-$i.pb" ] || fail "stop $s (${WAYS[$way]}): robot $i left no checkpoint"
    done
  fi
  echo "stop $s (${WAYS[$way]}): every process ended by itself, no finding"
  rm -rf "$run" "$WORK"/s"$s"-*.err
  PIDS=()
done
tsan=""
[ "$TSAN_REPORTS" = 0 ] || tsan=" ($TSAN_REPORTS ThreadSanitizer reports, all within libddsc)"
echo "ok: $STOPS stops, none with a finding$tsan"
