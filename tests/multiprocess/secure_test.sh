# DDS Security (launch/make_security.sh, --secure): a secure 3-robot swarm
# (two robots given their ids, one without --id that claims the id left and
# presents that robot's certificate) runs, gossips and reports; a
# participant without a certificate, or with one of another CA, is not let
# in: its forged frames reach no robot. With the swarm's own world
# certificate the same forged frames do arrive (and are dropped as from
# the far future): the refusals are the security's doing. A stolen robot
# certificate speaks for its robot only: robot 1's may not write in robot
# 2's partition (reports, gossip), and its reports and joins for robot 2
# from its own are dropped and said.
source "$(dirname "$0")/lib.sh" "$@"
bash "$SRC/launch/make_security.sh" "$WORK/sec" 3 "$DOMAIN" 2>/dev/null || fail "make_security.sh failed"
bash "$SRC/launch/make_security.sh" "$WORK/other" 3 "$DOMAIN" 2>/dev/null || fail "make_security.sh (another CA) failed"
cat >"$WORK/exp.txtpb" <<CFG
robots: 3
ticks: 10000000
seasons: [1]
seed: 5
output { sample_step: 500 window: 1000 evaluations: "all" }
CFG
ARGS=(--config "$WORK/exp.txtpb" --out "$WORK/run" --domain "$DOMAIN" --secure "$WORK/sec")
start monitor "$BIN/bin/monitor" "${ARGS[@]}" --quiet; MON=$LAST_PID
start world "$BIN/bin/world_server" "${ARGS[@]}" --quiet; WORLD=$LAST_PID
# Robots 0 and 1 given their ids; the third without --id claims the id
# left (the others hold theirs once they say they present their certificates).
for i in 0 1; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i; done
for _ in $(seq 600); do grep -q "presenting robot-1" "$WORK/robot1.err" 2>/dev/null && grep -q "presenting robot-0" "$WORK/robot0.err" 2>/dev/null && break; sleep 0.1; done
start robot2 "$BIN/bin/robot_node" "${ARGS[@]}"
for _ in $(seq 600); do grep -q "presenting" "$WORK/robot2.err" 2>/dev/null && break; sleep 0.1; done
grep -q "DDS Security on, presenting robot-2 " "$WORK/robot2.err" || fail "the robot without --id: $(cat "$WORK/robot2.err")"
EV="$WORK/run/evaluations.csv"
rows() { [ -f "$EV" ] && awk 'NR > 1' "$EV" | wc -l || echo 0; }
for _ in $(seq 600); do [ "$(rows)" -ge 6 ] && break; sleep 0.1; done
[ "$(rows)" -ge 6 ] || fail "the secure swarm never reported"
rogue() { "$BIN/bin/rogue_publisher" --domain "$DOMAIN" --robots 3 --wait 5 "$@" 2>>"$WORK/rogue.log"; }
# Without a valid certificate no reader of the swarm matches the rogue's
# writer, so it writes nothing (exit 1, and says so).
rogue frame 5000000 && fail "a participant without a certificate got its frames in"
rogue frame 5000000 --secure "$WORK/other" --identity world && fail "a certificate of another CA got its frames in"
[ "$(grep -c "no reader of the swarm matched us" "$WORK/rogue.log")" = 2 ] || fail "the refused rogues: $(cat "$WORK/rogue.log")"
rogue frame 5000000 --secure "$WORK/sec" --identity world || fail "with the swarm's own world certificate the rogue could not write: $(tail -1 "$WORK/rogue.log")"
# Robot 1's certificate, stolen: it may not write in robot 2's partition
# (Cyclone refuses the writer), and what it writes for robot 2 in its own
# is dropped by the world and the monitor, each saying why.
rogue report +1 --secure "$WORK/sec" --identity robot-1 --as 2 --robot 2 && fail "robot 1's certificate wrote in robot 2's partition"
tail -1 "$WORK/rogue.log" | grep -qi "security" || fail "the refused writer: $(tail -1 "$WORK/rogue.log")"
rogue genome --secure "$WORK/sec" --identity robot-1 --robot 2 && fail "robot 1's certificate sent gossip as robot 2"
tail -1 "$WORK/rogue.log" | grep -qi "security" || fail "the refused gossip writer: $(tail -1 "$WORK/rogue.log")"
rogue fitness --secure "$WORK/sec" --identity robot-1 --as 1 --robot 2 || fail "robot 1's certificate in its own partition: $(tail -1 "$WORK/rogue.log")"
rogue join --secure "$WORK/sec" --identity robot-1 --as 1 --robot 2 || fail "robot 1's join: $(tail -1 "$WORK/rogue.log")"
rogue motor --secure "$WORK/sec" --identity robot-1 --as 1 --robot 2 || fail "robot 1's motors: $(tail -1 "$WORK/rogue.log")"
# Nor may a robot's certificate write what only the world writes.
rogue finished 1 --secure "$WORK/sec" --identity robot-1 && fail "robot 1's certificate wrote the run's end"
tail -1 "$WORK/rogue.log" | grep -qi "security" || fail "the refused status writer: $(tail -1 "$WORK/rogue.log")"
for _ in $(seq 100); do grep -q "a motor for robot 2 from a writer in robot 1's partition" "$WORK/world.err" && break; sleep 0.1; done
grep -q "a report for robot 2 from a writer in robot 1's partition" "$WORK/monitor.err" || fail "the monitor did not say: $(grep dropped "$WORK/monitor.err")"
grep -q "a join for robot 2 from a writer in robot 1's partition" "$WORK/world.err" || fail "the world did not say: $(grep dropped "$WORK/world.err")"
grep -q "a motor for robot 2 from a writer in robot 1's partition" "$WORK/world.err" || fail "the world did not say: $(grep dropped "$WORK/world.err")"
kill -TERM "$WORLD"
wait_pid "$WORLD" 30; [ $? = 130 ] || fail "the stopped world did not exit 130"
wait_pid "$MON" 30 || fail "monitor exited $?"
for i in 0 1 2; do wait_pid "${PIDS[$((i + 2))]}" 30 || fail "robot $i exited $? ($(tail -1 "$WORK/robot$i.err"))"; done
for i in 0 1 2; do
  line=$(tail -1 "$WORK/robot$i.err")
  # Frames from the rogue holding the world's certificate (of its 3, the
  # frame writer's keep-last 2 may replace one before it leaves) get in, and
  # are dropped for coming from another process than the world (issue 33).
  echo "$line" | grep -q "from another process [1-3] ([1-3] frame)" || fail "robot $i: $line"
done
grep -q "evaluation report" <(tail -1 "$WORK/monitor.err") || fail "the monitor's count: $(tail -1 "$WORK/monitor.err")"
[ -e "$WORK/sec/ca.key.pem" ] && fail "the CA's key is left in the security folder"
grep -q "radio: [1-9][0-9]* sent, [1-9][0-9]* received" "$WORK"/run/robots/robot-0.log || fail "no gossip in the secure swarm"
echo "ok: the secure swarm ran ($(rows) evaluations); without a certificate or with another CA's, nothing got in"
