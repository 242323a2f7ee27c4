# Two swarms on one DDS domain, each with a run of its own (issue 33): the
# same robot ids, the same topics, and neither hears the other. Both finish
# correctly: every process exits 0, no world refuses an id, no process
# drops a sample from the other swarm, every robot's evaluations are in its
# own monitor's file, and each swarm's caches hold its own robots only.
# swarm_inspect with --run reads that run only (run b evaluates with tau 128,
# run a with 64); without it, every run on the domain.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$WORK/exp.txtpb" <<CFG
robots: 3
ticks: 20000
seasons: [1]
seed: 9
tau { fixed: 64 }
newscast { period: 20 }
output { sample_step: 500 window: 1000 evaluations: "all" }
CFG
# The inspectors start first, so that they know the domain before the
# swarms report (a loaded machine takes seconds to discover it).
INSPECTORS=()
watch() {  # NAME RUN-FLAGS...: the next 6 reports' taus into $WORK/NAME.jsonl
  local name="$1"; shift
  start "inspect-$name" "$BIN/bin/swarm_inspect" --domain "$DOMAIN" "$@" echo swarm_report --field tau --count 6 \
    --seconds 90 --json
  INSPECTORS+=("$LAST_PID")
}
watch a --run run-a >"$WORK/a.jsonl"
watch b --run run-b >"$WORK/b.jsonl"
watch all >"$WORK/all.jsonl"
declare -A WORLDS MONS
for run in a b; do
  A=(--config "$WORK/exp.txtpb" --out "$WORK/$run" --domain "$DOMAIN" --run "run-$run")
  [ "$run" = b ] && A+=(--tau 128)
  start "$run-monitor" "$BIN/bin/monitor" "${A[@]}" --quiet; MONS[$run]=$LAST_PID
  start "$run-world" "$BIN/bin/world_server" "${A[@]}" --quiet --deadline-ms 10000; WORLDS[$run]=$LAST_PID
  for i in 0 1 2; do start "$run-robot$i" "$BIN/bin/robot_node" "${A[@]}" --id $i; done
done
for p in "${INSPECTORS[@]}"; do wait_pid "$p" 120 || fail "swarm_inspect exited $?"; done
taus() { grep -o '"tau":[0-9]*' "$WORK/$1.jsonl" | sort -u | tr '\n' ' '; }
[ "$(taus a)" = '"tau":64 ' ] || fail "swarm_inspect --run run-a saw: $(taus a)"
[ "$(taus b)" = '"tau":128 ' ] || fail "swarm_inspect --run run-b saw: $(taus b)"
[ "$(wc -l <"$WORK/all.jsonl")" -ge 6 ] || fail "swarm_inspect without --run saw $(wc -l <"$WORK/all.jsonl") reports"
for run in a b; do
  wait_pid "${WORLDS[$run]}" 120 || fail "run $run: world_server exited $? ($(tail -2 "$WORK/$run-world.err"))"
  wait_pid "${MONS[$run]}" 30 || fail "run $run: monitor exited $? ($(tail -1 "$WORK/$run-monitor.err"))"
done
for p in "${PIDS[@]}"; do wait_pid "$p" 30 || fail "a robot exited $?"; done
for run in a b; do
  ! grep -q "refused" "$WORK/$run/world_server.log" || fail "run $run: the world refused a join: $(grep -m1 refused "$WORK/$run/world_server.log")"
  for f in "$WORK/$run-monitor.err" "$WORK/$run-world.err" "$WORK/$run"-robot*.err; do
    ! grep -q "from another process [1-9]" "$f" || fail "run $run: $(basename "$f"): $(tail -1 "$f")"
  done
  ev="$WORK/$run/evaluations.csv"
  for i in 0 1 2; do
    got=$(awk -F, -v r=$i 'NR > 1 && $1 == r' "$ev" | wc -l)
    said=$(tail -1 "$WORK/$run-robot$i.err" | grep -o '[0-9]* evaluations published' | grep -o '^[0-9]*')
    [ -n "$said" ] && [ "$got" = "$said" ] || fail "run $run: robot $i published ${said:-?}, the monitor holds $got"
    [ "$got" -ge 50 ] || fail "run $run: robot $i reported only $got evaluations"
  done
  fill=$(last_fill "$WORK/$run")
  [ "$fill" = 2 ] || fail "run $run: mean cache fill $fill at the end, not 2 (its own 2 peers)"
  grep -q '"complete": true' "$WORK/$run/summary.json" || fail "run $run: summary not complete"
done
echo "ok: two runs of 3 robots on domain $DOMAIN, each complete on its own"
