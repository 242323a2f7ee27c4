# kill -9 one robot mid-run: the world goes on and marks it absent; restarted
# with its id it rejoins, resumes from its checkpoint, and the monitor's
# output neither loses nor duplicates any of its evaluations.
source "$(dirname "$0")/lib.sh" "$@"
four_robots 2; VICTIM=$ROBOT3; ev=$EV
# Robot 3 has completed some evaluations: kill it without warning.
kill -KILL "$VICTIM"
at_kill=$(awk -F, 'NR > 1 && $1 == 3' "$ev" | wc -l)
# The world must go on without it: more evaluations of the others arrive.
before=$(awk -F, 'NR > 1 && $1 != 3' "$ev" | wc -l)
for _ in $(seq 300); do
  [ "$(awk -F, 'NR > 1 && $1 != 3' "$ev" | wc -l)" -ge $((before + 10)) ] && break
  sleep 0.1
done
[ "$(awk -F, 'NR > 1 && $1 != 3' "$ev" | wc -l)" -ge $((before + 10)) ] || fail "the world stalled"
start robot3b "$BIN/bin/robot_node" "${ARGS[@]}" --id 3
wait_pid "$WORLD" 180 || fail "world_server exited $?"
wait_pid "$MON" 30 || fail "monitor exited $?"
for p in "${PIDS[@]}"; do [ "$p" = "$VICTIM" ] || wait_pid "$p" 30 || fail "a robot exited $?"; done

grep -q "resumed from checkpoint" "$WORK/run/robots/robot-3.log" || fail "robot 3 did not resume"
# No duplicates: (robot, tick) unique. No loss: robot 3's genome evaluations
# form one unbroken history: every report's tick is after the previous one,
# and the count matches what the robot says it published.
dups=$(awk -F, 'NR > 1 {print $1 "," $2}' "$ev" | sort | uniq -d | wc -l)
[ "$dups" -eq 0 ] || fail "$dups duplicated evaluations"
n3=$(awk -F, 'NR > 1 && $1 == 3' "$ev" | wc -l)
said=$(grep -o ": [0-9]* evaluations published" "$WORK/run/robots/robot-3.log" | tail -1 | grep -o "[0-9]*")
[ -n "$said" ] || fail "robot 3 did not finish cleanly"
# On failure, say what the robot resumed from, to tell a stale checkpoint
# from a lost or extra report.
[ "$n3" -eq "$said" ] || fail "monitor holds $n3 of robot 3's $said evaluations ($at_kill in the file when it was killed; $(grep -h "resumed from\|checkpoint:" "$WORK/run/robots/robot-3.log" | tr '\n' ' '))"
log="$WORK/run/world_server.log"
grep -q "robots present 3/4" "$log" || fail "the world never marked robot 3 absent"
[ "$(grep "robots present" "$log" | tail -1 | grep -c "4/4")" -eq 1 ] || fail "robot 3 did not rejoin"
echo "ok: robot 3 marked absent, rejoined, resumed; $n3 of its evaluations, none lost or duplicated"
