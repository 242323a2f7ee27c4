# A robot started with an id that another running robot holds is refused
# with a clear message and exit status 2, and the run goes on with the first
# holder (two processes answering as robot 1 would both steer its body).
# The run is long; the test stops it once robot 1 has reported after the
# refusal.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$WORK/exp.txtpb" <<CFG
robots: 2
ticks: 10000000
seasons: [2]
seed: 7
tau { fixed: 64 }
output { sample_step: 500 window: 1000 evaluations: "all" }
CFG
start_swarm "$WORK/exp.txtpb" "$WORK/run" --quiet
start robot0 "$BIN/bin/robot_node" "${ARGS[@]}" --id 0; R0=$LAST_PID
start robot1 "$BIN/bin/robot_node" "${ARGS[@]}" --id 1; R1=$LAST_PID
# Robot 1 logs to the run folder once the world has granted it id 1.
for _ in $(seq 600); do [ -f "$WORK/run/robots/robot-1.log" ] && break; sleep 0.1; done
[ -f "$WORK/run/robots/robot-1.log" ] || fail "robot 1 was never granted its id"
start dup "$BIN/bin/robot_node" "${ARGS[@]}" --id 1; DUP=$LAST_PID
wait_pid "$DUP" 60; status=$?
[ "$status" = 2 ] || fail "the second robot 1 exited $status, want 2 ($(cat "$WORK/dup.err"))"
grep -q "refused id 1: another robot process holds it" "$WORK/dup.err" ||
  fail "no clear refusal: $(cat "$WORK/dup.err")"
grep -q "join refused (asked for 1)" "$WORK/run/world_server.log" || fail "the world did not log the refusal"
EV="$WORK/run/evaluations.csv"
robot1() { [ -f "$EV" ] && awk -F, 'NR > 1 && $1 == 1' "$EV" | wc -l || echo 0; }
before=$(robot1)
for _ in $(seq 600); do [ "$(robot1)" -ge $((before + 3)) ] && break; sleep 0.1; done
[ "$(robot1)" -ge $((before + 3)) ] || fail "robot 1 stopped reporting after the refusal"
kill -TERM "$WORLD"
wait_pid "$WORLD" 30; status=$?
[ "$status" = 130 ] || fail "the stopped world_server exited $status, not 130 ($(tail -2 "$WORK/world.err"))"
tail -1 "$WORK/world.err" | grep -q "exit 130 (stopped)" || fail "the world's last line: $(tail -1 "$WORK/world.err")"
wait_pid "$MON" 30 || fail "monitor exited $?"
wait_pid "$R0" 30 || fail "robot 0 exited $?"
wait_pid "$R1" 30 || fail "robot 1 exited $?"
echo "ok: the second process asking for id 1 was refused; robot 1 ran on"
