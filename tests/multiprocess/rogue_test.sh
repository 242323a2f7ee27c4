# Forged samples of every class (tests/multiprocess/rogue_publisher.cc)
# against a live 3-robot swarm: none stops it or enters its results. Frames
# from the far future, final statuses ahead of the world, reports from the
# future or past the run's end, a report whose fitness is not 100 plants /
# tau, and a genome with fitness 999,999 in the gossip are each dropped and
# counted by reason in the final lines; the swarm runs on and every process
# ends with the status its end deserves.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$WORK/exp.txtpb" <<CFG
robots: 3
ticks: 10000000
seasons: [1]
seed: 11
output { sample_step: 500 window: 1000 evaluations: "all" }
CFG
start_swarm "$WORK/exp.txtpb" "$WORK/run" --quiet
for i in 0 1 2; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i; done
EV="$WORK/run/evaluations.csv"
rows() { [ -f "$EV" ] && awk 'NR > 1' "$EV" | wc -l || echo 0; }
for _ in $(seq 600); do [ "$(rows)" -ge 6 ] && break; sleep 0.1; done
[ "$(rows)" -ge 6 ] || fail "the swarm never reported"
rogue() {
  "$BIN/bin/rogue_publisher" --domain "$DOMAIN" --robots 3 "$@" 2>>"$WORK/rogue.log" ||
    fail "rogue_publisher $* exited $?: $(tail -1 "$WORK/rogue.log")"
}
rogue frame +1000000                  # far ahead, within the run
rogue frame 18446744073709551000      # near 2^64
# The monitor's status reader keeps the last 64: a monitor that lags may
# never see one forged status among the world's, so the rogue keeps at it.
rogue finished +5000000 --every-ms 300  # "the run is over", from the future
rogue report 1000000000000000 --robot 1
# Reports and gossip as a rogue that keeps at it: one of them may be lost
# while the swarm discovers the rogue's writer.
rogue report +1000000 --robot 1 --every-ms 300
rogue fitness --robot 2 --every-ms 300
rogue genome --robot 0 --every-ms 300
before=$(rows)
for _ in $(seq 600); do [ "$(rows)" -ge $((before + 9)) ] && break; sleep 0.1; done
[ "$(rows)" -ge $((before + 9)) ] || fail "the swarm stopped reporting after the forged samples"
for p in "$MON" "$WORLD" "${PIDS[@]:2}"; do kill -0 "$p" 2>/dev/null || fail "process $p ended under the forged samples"; done
kill -TERM "$WORLD"
wait_pid "$WORLD" 30; status=$?
[ "$status" = 130 ] || fail "the stopped world exited $status, not 130"
wait_pid "$MON" 30 || fail "monitor exited $? ($(tail -1 "$WORK/monitor.err"))"
for i in 0 1 2; do wait_pid "${PIDS[$((i + 2))]}" 30 || fail "robot $i exited $? ($(tail -1 "$WORK/robot$i.err"))"; done
# Counted by reason in the final lines.
mline=$(tail -1 "$WORK/monitor.err")
count() { echo "$1" | grep -o "[0-9]* $2" | head -1 | grep -o "^[0-9]*"; }
[ "$(count "$mline" "beyond the run's end")" -ge 1 ] || fail "monitor: no report beyond the run counted: $mline"
[ "$(count "$mline" "reports and")" -ge 1 ] || fail "monitor: the reports from the future not counted: $mline"
[ "$(count "$mline" "statuses ahead of time")" -ge 1 ] || fail "monitor: the final status from the future not counted: $mline"
[ "$(count "$mline" "implausible")" -ge 1 ] || fail "monitor: the forged fitness not counted: $mline"
echo "$mline" | grep -q "exit 0 (done)" || fail "monitor's last line: $mline"
for i in 0 1 2; do
  line=$(tail -1 "$WORK/robot$i.err")
  [ "$(count "$line" "beyond the run")" -ge 1 ] || fail "robot $i: the frame near 2^64 not counted: $line"
  [ "$(count "$line" "ahead of time; final")" -ge 1 ] || fail "robot $i: the frame from the future not counted: $line"
  echo "$line" | grep -q "final statuses [1-9][0-9]* ahead of time" || fail "robot $i: the forged finished not counted: $line"
  echo "$line" | grep -q "exit 0 (done)" || fail "robot $i's last line: $line"
done
grep -q "dropped item: gene or fitness out of range" "$WORK"/run/robots/robot-[12].log ||
  fail "the genome with fitness 999,999 was not refused"
# Nothing forged in the results: no fitness of 1e300, no child of the forged
# genome, no row of the time series beyond the world's last tick.
max_f=$(awk -F, 'NR > 1 && $4 > m {m = $4} END {print m + 0}' "$EV")
awk -v m="$max_f" 'BEGIN {exit !(m < 5000)}' || fail "a fitness of $max_f in evaluations.csv"
forged=$(( (0 << 40) | 0xFFFFFF ))
awk -F, -v g="$forged" 'NR > 1 && ($8 == g || $9 == g)' "$EV" | grep -q . && fail "a child of the forged genome"
last=$(tail -1 "$WORK/world.err" | grep -o "^world_server: [0-9]*" | grep -o "[0-9]*$")
max_t=$(awk -F, 'NR > 1 && $1 > m {m = $1} END {print m + 0}' "$WORK/run/timeseries.csv")
[ "$max_t" -le "$last" ] || fail "timeseries.csv holds tick $max_t, beyond the world's $last"
echo "ok: 7 classes of forged samples dropped and counted; the swarm ran on ($last ticks); $mline"
