# kill -9 of the monitor mid-run, and a monitor started again on the same run
# folder while the run goes on: it continues from its checkpoint, the robots
# replay the reports it missed, and its files are those of a monitor that
# never died: every robot's evaluations once each (as many as the robot says
# it published), the time series one row per sample step, the summary
# complete.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$WORK/exp.txtpb" <<CFG
robots: 4
ticks: 30000
seasons: [1]
seed: 3
tau { fixed: 64 }
output { sample_step: 500 window: 1000 evaluations: "all" }
CFG
start_swarm "$WORK/exp.txtpb" "$WORK/run" --deadline-ms 50
for i in 0 1 2 3; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i; done
EV="$WORK/run/evaluations.csv"; TS="$WORK/run/timeseries.csv"
# Killed once it has written 40 evaluations and a checkpoint (before its
# first checkpoint, a second monitor would start the run's files afresh).
CP="$WORK/run/monitor_checkpoint.pb"
for _ in $(seq 600); do [ -f "$CP" ] && [ "$(wc -l <"$EV")" -ge 40 ] && break; sleep 0.1; done
[ -f "$CP" ] && [ "$(wc -l <"$EV")" -ge 40 ] || fail "no checkpoint and 40 evaluations from the monitor in 60 s"
kill -KILL "$MON"
# The run goes on without a monitor: 40 more reports.
"$BIN/bin/swarm_inspect" echo swarm_report --domain "$DOMAIN" --count 40 --seconds 30 --json >"$WORK/missed.jsonl" ||
  fail "swarm_inspect exited $?"
[ "$(wc -l <"$WORK/missed.jsonl")" = 40 ] || fail "only $(wc -l <"$WORK/missed.jsonl") reports while the monitor was dead"
start monitor2 "$BIN/bin/monitor" "${ARGS[@]}" --quiet; MON=$LAST_PID
wait_pid "$WORLD" 180 || fail "world_server exited $?"
wait_pid "$MON" 30 || fail "the restarted monitor exited $? ($(tail -n 3 "$WORK/monitor2.err"))"
for k in 2 3 4 5; do wait_pid "${PIDS[$k]}" 30 || fail "robot $((k - 2)) exited $?"; done
grep -q "resumed from" "$WORK/run/monitor.log" || fail "the monitor did not resume from its checkpoint"
dups=$(awk -F, 'NR > 1 {print $1 "," $2}' "$EV" | sort | uniq -d | wc -l)
[ "$dups" -eq 0 ] || fail "$dups duplicated evaluations"
for r in 0 1 2 3; do
  n=$(awk -F, -v r=$r 'NR > 1 && $1 == r' "$EV" | wc -l)
  said=$(grep -o ": [0-9]* evaluations published" "$WORK/run/robots/robot-$r.log" | tail -1 | grep -o "[0-9]*")
  [ "$n" = "$said" ] || fail "evaluations.csv holds $n of robot $r's $said evaluations"
done
# One row per 500 ticks, in order, none missing or twice.
rows=$(awk -F, 'NR > 1 { if ($1 != 500 * (NR - 1)) bad++; n++ } END { print n + 0, bad + 0 }' "$TS")
[ "$rows" = "60 0" ] || fail "timeseries.csv: rows, out of place: $rows (want 60 0)"
grep -q '"complete": true' "$WORK/run/summary.json" || fail "the summary is not complete"
echo "ok: the monitor killed after $(wc -l <"$WORK/missed.jsonl") unseen reports, restarted: every evaluation once, 60 time-series rows, summary complete"
