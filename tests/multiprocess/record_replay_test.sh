# swarm_inspect record and replay: a short 3-robot run is echoed live and
# recorded; the recording, replayed onto another domain, echoes the very
# reports the monitor wrote (as sets: readers may interleave robots
# differently), and so does the live echo. A recording cut short replays
# up to its last whole record; a file that is no recording is refused.
source "$(dirname "$0")/lib.sh" "$@"
INSPECT="$BIN/bin/swarm_inspect"
REPLAY_DOMAIN=$((DOMAIN + 2))
FIELDS=(--field robot,tick,tau,plants,genome_id --csv)
# start_out NAME CMD...: as start, with stdout to $WORK/NAME.out
start_out() {
  local name="$1"; shift
  "$@" >"$WORK/$name.out" 2>"$WORK/$name.err" &
  PIDS+=("$!")
  LAST_PID=$!
}
cat >"$WORK/exp.txtpb" <<CFG
robots: 3
ticks: 6000
seasons: [2]
seed: 5
tau { fixed: 64 }
output { sample_step: 500 window: 1000 evaluations: "all" }
CFG
# The inspectors first: their readers exist before any report is written.
start_out live "$INSPECT" echo swarm_report --domain "$DOMAIN" "${FIELDS[@]}"; LIVE=$LAST_PID
start_out rec "$INSPECT" record "$WORK/run.rec" --domain "$DOMAIN" --topic swarm_report --json; REC=$LAST_PID
start_swarm "$WORK/exp.txtpb" "$WORK/run" --quiet
for i in 0 1 2; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i; done
wait_pid "$WORLD" 120 || fail "world_server exited $?"
wait_pid "$MON" 30 || fail "monitor exited $?"
# The monitor's rows, as echo prints them.
tail -n +2 "$WORK/run/evaluations.csv" | awk -F, '{ print $1 "," $2 "," $3 "," $5 "," $7 }' | sort >"$WORK/monitor.csv"
reports=$(wc -l <"$WORK/monitor.csv")
[ "$reports" -ge 50 ] || fail "only $reports reports"
kill -INT "$LIVE" "$REC"
wait_pid "$LIVE" 30 || fail "live echo exited $?"
wait_pid "$REC" 30 || fail "record exited $? ($(cat "$WORK/rec.err"))"
grep -q "\"swarm_report\":$reports}" "$WORK/rec.out" || fail "recorded $(cat "$WORK/rec.out"), want $reports reports"
tail -n +2 "$WORK/live.out" | sort | diff - "$WORK/monitor.csv" >/dev/null ||
  fail "the live echo differs from the monitor's rows"

# Replay onto a domain of its own, to an echo with reliable readers that
# stops once it has every report.
start_out replayed "$INSPECT" echo swarm_report --domain "$REPLAY_DOMAIN" --reliable --count "$reports" "${FIELDS[@]}"
ECHO=$LAST_PID
"$INSPECT" replay "$WORK/run.rec" --domain "$REPLAY_DOMAIN" --rate 0 --wait-readers 30 2>"$WORK/replay.err" ||
  fail "replay exited $? ($(cat "$WORK/replay.err"))"
grep -q "replayed $reports samples" "$WORK/replay.err" || fail "replay: $(cat "$WORK/replay.err")"
wait_pid "$ECHO" 30 || fail "the echo of the replay exited $? ($(cat "$WORK/replayed.err"))"
tail -n +2 "$WORK/replayed.out" | sort | diff - "$WORK/monitor.csv" >/dev/null ||
  fail "the replay's echo differs from the monitor's rows"

# A recording cut short replays up to its last whole record.
size=$(stat -c %s "$WORK/run.rec")
head -c $((size - 7)) "$WORK/run.rec" >"$WORK/cut.rec"
"$INSPECT" replay "$WORK/cut.rec" --domain "$REPLAY_DOMAIN" --rate 0 --wait-readers 0 2>"$WORK/cut.err"; s=$?
[ "$s" = 1 ] && grep -q "sample $reports: broken off" "$WORK/cut.err" &&
  grep -q "replayed $((reports - 1)) samples" "$WORK/cut.err" || fail "cut recording: exit $s, $(cat "$WORK/cut.err")"
echo "not a recording" >"$WORK/bad.rec"
"$INSPECT" replay "$WORK/bad.rec" --domain "$REPLAY_DOMAIN" 2>"$WORK/bad.err"; s=$?
[ "$s" = 2 ] && grep -q "bad.rec: not a swarm_inspect recording" "$WORK/bad.err" || fail "bad file: exit $s"
echo "ok: $reports reports echoed live, recorded, replayed and echoed again, all the monitor's"
