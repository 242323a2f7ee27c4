# kill -9 of the monitor mid-run, three times, and each time a monitor
# started again on the same run folder while the run goes on: it continues from its checkpoint, the robots
# replay the reports it missed, and its files are those of a monitor that
# never died: every robot's evaluations once each (as many as the robot says
# it published), the time series one row per sample step, the summary
# complete.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$WORK/exp.txtpb" <<CFG
robots: 4
ticks: 60000
seasons: [1]
seed: 3
tau { fixed: 64 }
output { sample_step: 500 window: 1000 evaluations: "all" }
CFG
start_swarm "$WORK/exp.txtpb" "$WORK/run" --deadline-ms 50
for i in 0 1 2 3; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i; done
EV="$WORK/run/evaluations.csv"; TS="$WORK/run/timeseries.csv"
# Killed three times, each once it has written 40 more evaluations and a
# checkpoint (before its first checkpoint, a second monitor would start the
# run's files afresh); each time the run goes on without a monitor for 150
# reports (about 2,400 ticks), then a monitor is started again with the
# same flags. (That its tick bound starts at the world's status, not at the
# checkpoint, is tests/monitor's: here discovery alone takes long enough
# for a bound growing 100,000 ticks a second to pass the gap.)
CP="$WORK/run/monitor_checkpoint.pb"
missed=0
for k in 1 2 3; do
  want=$(( $( [ -f "$EV" ] && wc -l <"$EV" || echo 0) + 40 ))
  : >"$WORK/cp.mark"  # the checkpoint must be newer than this
  for _ in $(seq 600); do
    [ -f "$CP" ] && [ "$CP" -nt "$WORK/cp.mark" ] && [ "$(wc -l <"$EV")" -ge "$want" ] && break
    sleep 0.1
  done
  [ -f "$CP" ] && [ "$CP" -nt "$WORK/cp.mark" ] && [ "$(wc -l <"$EV")" -ge "$want" ] ||
    fail "kill $k: no new checkpoint and $want evaluations from the monitor in 60 s"
  kill -KILL "$MON"
  "$BIN/bin/swarm_inspect" echo swarm_report --domain "$DOMAIN" --count 150 --seconds 30 --json >"$WORK/missed$k.jsonl" ||
    fail "swarm_inspect exited $?"
  n=$(wc -l <"$WORK/missed$k.jsonl")
  [ "$n" = 150 ] || fail "only $n reports while the monitor was dead ($k)"
  missed=$((missed + n))
  start "monitor$((k + 1))" "$BIN/bin/monitor" "${ARGS[@]}" --quiet; MON=$LAST_PID
done
wait_pid "$WORLD" 180 || fail "world_server exited $?"
wait_pid "$MON" 30 || fail "the restarted monitor exited $? ($(tail -n 3 "$WORK/monitor4.err"))"
for k in 2 3 4 5; do wait_pid "${PIDS[$k]}" 30 || fail "robot $((k - 2)) exited $?"; done
[ "$(grep -c "resumed from" "$WORK/run/monitor.log")" -ge 3 ] || fail "the monitor did not resume from its checkpoint three times"
dups=$(awk -F, 'NR > 1 {print $1 "," $2}' "$EV" | sort | uniq -d | wc -l)
[ "$dups" -eq 0 ] || fail "$dups duplicated evaluations"
for r in 0 1 2 3; do
  n=$(awk -F, -v r=$r 'NR > 1 && $1 == r' "$EV" | wc -l)
  said=$(grep -o ": [0-9]* evaluations published" "$WORK/run/robots/robot-$r.log" | tail -1 | grep -o "[0-9]*")
  [ "$n" = "$said" ] || fail "evaluations.csv holds $n of robot $r's $said evaluations"
done
# One row per 500 ticks, in order, none missing or twice.
rows=$(awk -F, 'NR > 1 { if ($1 != 500 * (NR - 1)) bad++; n++ } END { print n + 0, bad + 0 }' "$TS")
[ "$rows" = "120 0" ] || fail "timeseries.csv: rows, out of place: $rows (want 120 0)"
grep -q '"complete": true' "$WORK/run/summary.json" || fail "the summary is not complete"
mline=$(tail -1 "$WORK/monitor4.err")
echo "$mline" | grep -q " 0 reports and 0 statuses ahead of time" || fail "the last monitor dropped reports as ahead of time: $mline"
echo "ok: the monitor killed three times, $missed reports unseen, restarted each time: every evaluation once, 120 time-series rows, summary complete"
