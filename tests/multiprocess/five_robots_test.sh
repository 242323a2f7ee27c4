# A world, 5 robots and a monitor run 2,000 ticks over DDS: reports arrive,
# and newscast caches fill over DDS gossip (each robot learns the 4 others).
source "$(dirname "$0")/lib.sh" "$@"
cat >"$WORK/exp.txtpb" <<CFG
robots: 5
ticks: 2000
seasons: [2]
seed: 5
tau { fixed: 64 }
newscast { period: 20 }
output { sample_step: 500 window: 1000 evaluations: "all" }  # re-evaluations too
CFG
# A long deadline: a machine that stalls for 200 ms must not mark a robot
# absent here (that is the frozen-robot test's subject); the count below
# assumes every robot answers every frame.
start_swarm "$WORK/exp.txtpb" "$WORK/run" --quiet --deadline-ms 10000
for i in 0 1 2 3 4; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i; done
wait_pid "$WORLD" 120 || fail "world_server exited $? ($(cat "$WORK/world.err"))"
wait_pid "$MON" 30 || fail "monitor exited $?"
for p in "${PIDS[@]}"; do wait_pid "$p" 30 || fail "a robot exited $?"; done

ev="$WORK/run/evaluations.csv"
rows=$(($(wc -l <"$ev") - 1))
# 5 robots x 2000 ticks / tau 64 = 155 evaluations, give or take the first.
[ "$rows" -ge 150 ] || fail "only $rows evaluation reports arrived"
for r in 0 1 2 3 4; do
  n=$(awk -F, -v r=$r 'NR > 1 && $1 == r' "$ev" | wc -l)
  [ "$n" -ge 30 ] || fail "robot $r reported $n evaluations"
done
fill=$(last_fill "$WORK/run")
[ "$fill" = 4 ] || fail "mean cache fill at the end is $fill, not 4"
grep -q '"complete": true' "$WORK/run/summary.json" || fail "summary not complete"
echo "ok: $rows reports, caches full (4 of 4 peers)"
