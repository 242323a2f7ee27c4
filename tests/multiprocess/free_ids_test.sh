# Robots started without --id (as a container orchestrator starts N identical
# ones) ask the world for a free id: four of them for a 3-robot world get the
# ids 0, 1 and 2 once each, the fourth is told there is none and exits 1, and
# the run completes with reports from all three.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$WORK/exp.txtpb" <<CFG
robots: 3
ticks: 6000
seasons: [2]
seed: 7
tau { fixed: 64 }
output { sample_step: 500 window: 1000 evaluations: "all" }  # re-evaluations too
CFG
# The robots first, the world after them: the world then learns of all four
# claims at once and refuses the fourth before its run (of a fraction of a
# second) can end. A fourth robot slow to start (a sanitized build) whose
# claim came after the run's end was answered by nobody.
ARGS=(--config "$WORK/exp.txtpb" --out "$WORK/run" --domain "$DOMAIN")
ROBOTS=()
for i in 0 1 2 3; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}"; ROBOTS+=("$LAST_PID"); done
start_swarm "$WORK/exp.txtpb" "$WORK/run" --quiet
wait_pid "$WORLD" 120 || fail "world_server exited $? ($(cat "$WORK/world.err"))"
wait_pid "$MON" 30 || fail "monitor exited $?"
ok=0; refused=0
for k in 0 1 2 3; do
  if wait_pid "${ROBOTS[$k]}" 30; then
    ok=$((ok + 1))
  else
    grep -q "no free robot id" "$WORK/robot$k.err" || fail "robot$k failed: $(cat "$WORK/robot$k.err")"
    refused=$((refused + 1))
  fi
done
[ "$ok" = 3 ] && [ "$refused" = 1 ] || fail "$ok robots ran and $refused were refused (want 3 and 1)"
for r in 0 1 2; do
  [ -f "$WORK/run/robots/robot-$r.log" ] || fail "no robot was given id $r"
  n=$(awk -F, -v r=$r 'NR > 1 && $1 == r' "$WORK/run/evaluations.csv" | wc -l)
  [ "$n" -ge 15 ] || fail "robot $r reported $n evaluations"
done
[ "$(ls "$WORK/run/robots" | grep -c '^robot-.*\.log$')" = 3 ] || fail "robot logs: $(ls "$WORK/run/robots")"
grep -q '"complete": true' "$WORK/run/summary.json" || fail "summary not complete"
echo "ok: ids 0, 1, 2 granted once each; the fourth robot was refused"
