# kill -9 of 2 of 8 robots mid-run (docs/robustness.md): the world and the
# other robots go on; once their items are older than max_item_age (3,000
# ticks) no cache holds the dead robots; restarted from their checkpoints,
# they resume and rejoin the overlay (other caches hold them again); the
# monitor's output loses and duplicates none of their evaluations. The
# caches are read live from the reports with swarm_inspect.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$WORK/exp.txtpb" <<CFG
robots: 8
ticks: 40000
seasons: [1]
seed: 6
tau { fixed: 64 }
newscast { period: 20 }
output { sample_step: 500 window: 1000 evaluations: "all" }
CFG
start_swarm "$WORK/exp.txtpb" "$WORK/run" --deadline-ms 50
declare -A PID
for i in 0 1 2 3 4 5 6 7; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i; PID[$i]=$LAST_PID; done
EV="$WORK/run/evaluations.csv"; TS="$WORK/run/timeseries.csv"
reported() { awk -F, -v r="$1" 'NR > 1 && $1 == r' "$EV" 2>/dev/null | wc -l; }
last_tick() { tail -n 1 "$TS" 2>/dev/null | cut -d, -f1 | grep -x '[0-9]*' || echo 0; }
for _ in $(seq 600); do [ "$(reported 6)" -ge 5 ] && [ "$(reported 7)" -ge 5 ] && break; sleep 0.1; done
[ "$(reported 6)" -ge 5 ] && [ "$(reported 7)" -ge 5 ] || fail "robots 6 and 7 never reported"
kill -KILL "${PID[6]}" "${PID[7]}"
# The latest tick any report came from: the world was at least there.
killed_at=$(awk -F, 'NR > 1 && $2 > m { m = $2 } END { print m + 0 }' "$EV")
# max_item_age, then 1,500 ticks for the caches' once-a-period check and
# the reports that show it.
for _ in $(seq 1200); do [ "$(last_tick)" -ge $((killed_at + 4500)) ] && break; sleep 0.1; done
[ "$(last_tick)" -ge $((killed_at + 4500)) ] || fail "the world stalled after the kill (tick $(last_tick), killed at $killed_at)"
INSPECT=("$BIN/bin/swarm_inspect" echo swarm_report --domain "$DOMAIN" --field robot,tick,cache_peers --json)
"${INSPECT[@]}" --seconds 2 >"$WORK/dead.jsonl" || fail "swarm_inspect exited $?"
holds() {  # FILE ROBOT: reports (of other robots) whose cache holds ROBOT
  grep -v "^{\"robot\":$2," "$1" | grep -o '"cache_peers":\[[^]]*\]' | grep -c "[[,]$2[],]"
}
n=$(wc -l <"$WORK/dead.jsonl")
[ "$n" -ge 10 ] || fail "only $n reports seen while robots 6 and 7 were dead"
grep -q '^{"robot":[67],' "$WORK/dead.jsonl" && fail "a report from a dead robot"
h6=$(holds "$WORK/dead.jsonl" 6); h7=$(holds "$WORK/dead.jsonl" 7)
[ "$h6" = 0 ] && [ "$h7" = 0 ] || fail "$h6 and $h7 of $n caches still hold robots 6 and 7, $(( $(last_tick) - killed_at )) ticks after the kill"
start robot6b "$BIN/bin/robot_node" "${ARGS[@]}" --id 6
start robot7b "$BIN/bin/robot_node" "${ARGS[@]}" --id 7
# Rejoined: within 30 s, other robots' caches hold both again.
rejoined=no
for _ in $(seq 15); do
  "${INSPECT[@]}" --seconds 2 >"$WORK/back.jsonl" || fail "swarm_inspect exited $?"
  [ "$(holds "$WORK/back.jsonl" 6)" -gt 0 ] && [ "$(holds "$WORK/back.jsonl" 7)" -gt 0 ] && { rejoined=yes; break; }
done
[ "$rejoined" = yes ] || fail "robots 6 and 7 are not in the others' caches after their restart"
wait_pid "$WORLD" 180 || fail "world_server exited $?"
wait_pid "$MON" 30 || fail "monitor exited $?"
for p in "${PIDS[@]}"; do
  [ "$p" = "${PID[6]}" ] || [ "$p" = "${PID[7]}" ] || [ "$p" = "$MON" ] || [ "$p" = "$WORLD" ] || wait_pid "$p" 30 ||
    fail "a robot exited $?"
done
dups=$(awk -F, 'NR > 1 {print $1 "," $2}' "$EV" | sort | uniq -d | wc -l)
[ "$dups" -eq 0 ] || fail "$dups duplicated evaluations"
for r in 6 7; do
  grep -q "resumed from checkpoint" "$WORK/run/robots/robot-$r.log" || fail "robot $r did not resume"
  said=$(grep -o ": [0-9]* evaluations published" "$WORK/run/robots/robot-$r.log" | tail -1 | grep -o "[0-9]*")
  [ "$(reported $r)" = "$said" ] || fail "the monitor holds $(reported $r) of robot $r's $said evaluations"
done
echo "ok: killed at tick $killed_at, no cache held robots 6 and 7 from tick $((killed_at + 4500)) ($n reports); restarted, they rejoined; evaluations: none lost or duplicated"
