# Forged samples of every class (tests/multiprocess/rogue_publisher.cc)
# against a live 3-robot swarm: none stops it or enters its results. Frames
# and final statuses from a second "world", and motors and reports for
# robots from a process that did not join as them (reports from the future,
# past the run's end, and with a fitness that is not 100 plants / tau) are
# dropped for who wrote them (issue 33); a genome with fitness 999,999 in
# the gossip for what it holds. Each is counted by reason in the final
# lines; the swarm runs on and every process ends with the status its end
# deserves. (What the monitor's ReportLimits and the tick bounds refuse of
# a sample from the right process is tests/monitor's and tests/robot_node's.)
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
rogue motor --robot 1 --count 20 --every-ms 20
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
# Reports from a process that did not join as their robot, and statuses
# from one that is not the world, are dropped for who wrote them.
[ "$(count "$mline" "evaluation report[,)]")" -ge 4 ] || fail "monitor: the forged reports not counted: $mline"
[ "$(count "$mline" "world status")" -ge 1 ] || fail "monitor: the final status of a second world not counted: $mline"
echo "$mline" | grep -q "exit 0 (done)" || fail "monitor's last line: $mline"
for i in 0 1 2; do
  line=$(tail -1 "$WORK/robot$i.err")
  [ "$(count "$line" "frame[,)]")" -ge 1 ] || fail "robot $i: the frames of a second world not counted: $line"
  [ "$(count "$line" "world status")" -ge 1 ] || fail "robot $i: the forged finished not counted: $line"
  echo "$line" | grep -q "exit 0 (done)" || fail "robot $i's last line: $line"
done
wline=$(tail -1 "$WORK/world.err")
[ "$(count "$wline" "motor[,)]")" -ge 1 ] || fail "world: the motors for robot 1 from another process not counted: $wline"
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
echo "ok: 8 classes of forged samples dropped and counted; the swarm ran on ($last ticks); $mline"
