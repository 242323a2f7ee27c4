# DDS Security (launch/make_security.sh, --secure): a secure 3-robot swarm
# (two robots with certificates of their own, one with the robots' shared
# one) runs, gossips and reports; a participant without a certificate, or with
# one of another CA, is not let in: its forged frames reach no robot. With
# the swarm's own world certificate the same forged frames do arrive (and
# are dropped as from the far future): the refusals are the security's doing.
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
# Robots 0 and 1 with their own certificates; the third without --id takes
# a free id and presents the robots' shared one.
# (It starts once the others hold theirs: else it may take id 0 first.)
for i in 0 1; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i; done
for _ in $(seq 600); do [ -f "$WORK/run/robots/robot-0.log" ] && [ -f "$WORK/run/robots/robot-1.log" ] && break; sleep 0.1; done
[ -f "$WORK/run/robots/robot-1.log" ] || fail "robots 0 and 1 were never granted their ids"
start robot2 "$BIN/bin/robot_node" "${ARGS[@]}"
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
[ -e "$WORK/sec/ca.key.pem" ] && fail "the CA's key is left in the security folder"
grep -q "radio: [1-9][0-9]* sent, [1-9][0-9]* received" "$WORK"/run/robots/robot-0.log || fail "no gossip in the secure swarm"
echo "ok: the secure swarm ran ($(rows) evaluations); without a certificate or with another CA's, nothing got in"
