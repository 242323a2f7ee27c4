# The proof that only the transport differs: with gossip off and the same
# seed, the multi-process run's evaluation reports and time series are
# bit-identical to the one-process runner's.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$WORK/exp.txtpb" <<CFG
robots: 5
ticks: 4000
seasons: [3]
seed: 11
newscast { enabled: false }
output { sample_step: 500 window: 1000 evaluations: "all" }  # re-evaluations too
CFG
# A long deadline: a robot marked absent after a stall of this machine
# would stand still and change the run (absence is the frozen-robot test's).
start_swarm "$WORK/exp.txtpb" "$WORK/dds" --quiet --deadline-ms 10000
for i in 0 1 2 3 4; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i; done
wait_pid "$WORLD" 120 || fail "world_server exited $?"
wait_pid "$MON" 30 || fail "monitor exited $?"
"$BIN/bin/swarm_run" --config "$WORK/exp.txtpb" --out "$WORK/one" --quiet || fail "swarm_run failed"
rows=$(($(wc -l <"$WORK/one/evaluations.csv") - 1))
[ "$rows" -ge 20 ] || fail "too few evaluations ($rows) to compare"
cmp "$WORK/dds/evaluations.csv" "$WORK/one/evaluations.csv" || fail "evaluations.csv differ"
cmp "$WORK/dds/timeseries.csv" "$WORK/one/timeseries.csv" || fail "timeseries.csv differ"
echo "ok: $rows evaluation reports bit-identical"
