# kill -9 of the world server mid-run: the robots and the monitor notice
# within their idle timeout and exit 1 with a clear message; the monitor's
# files hold the run up to the last tick it saw, and say it is incomplete.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$WORK/exp.txtpb" <<CFG
robots: 3
ticks: 10000000
seasons: [1]
seed: 4
tau { fixed: 64 }
output { sample_step: 1000 window: 2000 evaluations: "all" }
CFG
ARGS=(--config "$WORK/exp.txtpb" --out "$WORK/run" --domain "$DOMAIN")
start monitor "$BIN/bin/monitor" "${ARGS[@]}" --quiet --idle-timeout 3; MON=$LAST_PID
start world "$BIN/bin/world_server" "${ARGS[@]}" --quiet; WORLD=$LAST_PID
ROBOTS=()
for i in 0 1 2; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i --idle-timeout 3; ROBOTS+=("$LAST_PID"); done
TS="$WORK/run/timeseries.csv"
for _ in $(seq 600); do [ -f "$TS" ] && [ "$(wc -l <"$TS")" -ge 4 ] && break; sleep 0.1; done
[ "$(wc -l <"$TS")" -ge 4 ] || fail "the run never got going"
kill -KILL "$WORLD"
wait_pid "$MON" 30; status=$?
[ "$status" = 1 ] || fail "the monitor exited $status, want 1 ($(cat "$WORK/monitor.err"))"
grep -q "no status from the world for 3 s: the world is gone" "$WORK/monitor.err" ||
  fail "the monitor did not say why: $(cat "$WORK/monitor.err")"
for k in 0 1 2; do
  wait_pid "${ROBOTS[$k]}" 30; status=$?
  [ "$status" = 1 ] || fail "robot $k exited $status, want 1 ($(cat "$WORK/robot$k.err"))"
  grep -q "no frame for 3 s: the world is gone" "$WORK/robot$k.err" ||
    fail "robot $k did not say why: $(cat "$WORK/robot$k.err")"
done
grep -q '"complete": false' "$WORK/run/summary.json" || fail "summary missing or not marked incomplete"
rows=$(($(wc -l <"$TS") - 1))
[ "$rows" -ge 3 ] || fail "timeseries.csv kept $rows rows"
tail -c 1 "$TS" | od -An -c | grep -q '\\n' || fail "timeseries.csv ends mid-row"
echo "ok: world killed; monitor and 3 robots exited 1 with a reason; $rows rows kept"
