# With gossip on, the distributed swarm evolves like the one-process one:
# over seeds 1-4 (5 robots, season 2, tau 64, 20,000 ticks, ~1,500
# evaluations a run) the mean evaluation fitness of the DDS runs and of the
# one-process runs are compared by Welch's t statistic; |t| must stay below
# 3.7 (two-sided p ~ 0.01 at ~6 degrees of freedom). Not bit-identical:
# over DDS a gossip message arrives a few ticks later than over the
# in-memory radio, so the runs diverge after the first exchange.
source "$(dirname "$0")/lib.sh" "$@"
mean_fitness() { awk -F, 'NR > 1 {s += $4; n++} END {printf "%.6f\n", s / n}' "$1"; }
for seed in 1 2 3 4; do
  cat >"$WORK/exp$seed.txtpb" <<CFG
robots: 5
ticks: 20000
seasons: [2]
seed: $seed
tau { fixed: 64 }
newscast { period: 50 }
output { sample_step: 1000 window: 5000 evaluations: "all" }  # re-evaluations too
CFG
  start_swarm "$WORK/exp$seed.txtpb" "$WORK/dds$seed" --quiet
  ROBOTS=()
  for i in 0 1 2 3 4; do
    start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i
    ROBOTS+=("$LAST_PID")
  done
  wait_pid "$WORLD" 120 || fail "world_server exited $?"
  wait_pid "$MON" 30 || fail "monitor exited $?"
  for p in "${ROBOTS[@]}"; do wait_pid "$p" 30 || fail "a robot exited $?"; done
  "$BIN/bin/swarm_run" --config "$WORK/exp$seed.txtpb" --out "$WORK/one$seed" --quiet || fail "swarm_run"
  fill=$(tail -1 "$WORK/dds$seed/evaluations.csv" | cut -d, -f12)
  [ "$fill" -ge 3 ] || fail "seed $seed: gossip did not spread over DDS (cache fill $fill)"
  echo "$(mean_fitness "$WORK/dds$seed/evaluations.csv") $(mean_fitness "$WORK/one$seed/evaluations.csv")" >>"$WORK/means"
done
cat "$WORK/means"
t=$(awk '{a[NR]=$1; b[NR]=$2} END {
  n = NR; for (i = 1; i <= n; i++) {ma += a[i]; mb += b[i]} ma /= n; mb /= n;
  for (i = 1; i <= n; i++) {va += (a[i]-ma)^2; vb += (b[i]-mb)^2} va /= n - 1; vb /= n - 1;
  se = sqrt(va / n + vb / n); if (se == 0) se = 1e-12;
  printf "%.3f", (ma - mb) / se }' "$WORK/means")
echo "Welch t = $t (DDS minus one process)"
awk -v t="$t" 'BEGIN { exit !(t < 3.7 && t > -3.7) }' || fail "fitness differs: t = $t"
echo "ok: statistically indistinguishable, t = $t"
