# A robot that is ready long before the others waits for the world's first
# frame as long as the world lives (the world waits up to its
# --start-timeout for every robot, longer than a robot's --idle-timeout);
# and a world killed before its first frame still ends that robot, with a
# reason, once the world's lease runs out.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$WORK/exp.txtpb" <<CFG
robots: 2
ticks: 2000
seasons: [2]
seed: 5
tau { fixed: 64 }
output { sample_step: 500 window: 1000 evaluations: "none" }
CFG
running() { grep -q "robot $1 running" "$WORK/$2/robots/robot-$1.log" 2>/dev/null; }
start_swarm "$WORK/exp.txtpb" "$WORK/run" --quiet
start robot0 "$BIN/bin/robot_node" "${ARGS[@]}" --id 0 --idle-timeout 2 --discovery-timeout 1; R0=$LAST_PID
for _ in $(seq 600); do running 0 run && break; sleep 0.1; done
running 0 run || fail "robot 0 never started running"
# The subject is time passing: robot 0 waits past its idle bound.
sleep 4
kill -0 "$R0" 2>/dev/null || fail "robot 0 gave up while the world waited ($(tail -n 2 "$WORK/robot0.err"))"
start robot1 "$BIN/bin/robot_node" "${ARGS[@]}" --id 1; R1=$LAST_PID
wait_pid "$WORLD" 60 || fail "world_server exited $? ($(cat "$WORK/world.err"))"
wait_pid "$MON" 30 || fail "monitor exited $?"
wait_pid "$R0" 30 || fail "robot 0 exited $? ($(tail -n 2 "$WORK/robot0.err"))"
wait_pid "$R1" 30 || fail "robot 1 exited $? ($(tail -n 2 "$WORK/robot1.err"))"
grep -q "starting with 2 of 2 robots" "$WORK/run/world_server.log" || fail "the world did not start with both"

# The world killed while robot 0 waits for its first frame. A lease of 4 s
# (60 s by default) has robot 0 forget the killed world soon.
sed 's|<LeaseDuration>60 s</LeaseDuration>|<LeaseDuration>4 s</LeaseDuration>|' \
  "$SRC/launch/cyclonedds-loopback.xml" >"$WORK/short-lease.xml"
grep -q "4 s</LeaseDuration>" "$WORK/short-lease.xml" || fail "no lease in launch/cyclonedds-loopback.xml"
start_swarm "$WORK/exp.txtpb" "$WORK/run2" --quiet --dds-config "$WORK/short-lease.xml"
ARGS+=(--dds-config "$WORK/short-lease.xml")
start robot0b "$BIN/bin/robot_node" "${ARGS[@]}" --id 0 --idle-timeout 2 --discovery-timeout 1; R0=$LAST_PID
for _ in $(seq 600); do running 0 run2 && break; sleep 0.1; done
running 0 run2 || fail "robot 0 never started running (second run)"
kill -KILL "$WORLD"
wait_pid "$R0" 30; status=$?
[ "$status" = 1 ] || fail "robot 0 exited $status after the world was killed, want 1"
grep -q "the world is gone" "$WORK/robot0b.err" || fail "no reason given: $(cat "$WORK/robot0b.err")"
kill -TERM "$MON"; wait_pid "$MON" 30
echo "ok: an early robot waited for the world; a killed world still ended it"
