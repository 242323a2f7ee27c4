# swarm_inspect against a live 3-robot swarm: robots 0 and 1 lose 30% of
# their outgoing radio packets (Cyclone's XmitLossiness), robot 2 none.
# ls lists every topic and participant; echo shows what the monitor writes;
# hz sees one frame per status; links measures 30% +/- 7% loss from 0 and 1
# and about none from 2; gossip finds one strongly connected component; bad
# input gets a clear error and no hang.
source "$(dirname "$0")/lib.sh" "$@"
INSPECT="$BIN/bin/swarm_inspect"
cat >"$WORK/exp.txtpb" <<CFG
robots: 3
ticks: 100000000
seasons: [2]
seed: 9
tau { fixed: 64 }
newscast { period: 10 }
output { sample_step: 500 window: 1000 evaluations: "all" }
CFG
start_swarm "$WORK/exp.txtpb" "$WORK/run" --quiet
start robot0 "$BIN/bin/robot_node" "${ARGS[@]}" --id 0 --radio-loss-permille 300
start robot1 "$BIN/bin/robot_node" "${ARGS[@]}" --id 1 --radio-loss-permille 300
start robot2 "$BIN/bin/robot_node" "${ARGS[@]}" --id 2
EV="$WORK/run/evaluations.csv"
for _ in $(seq 600); do [ -f "$EV" ] && [ "$(wc -l <"$EV")" -ge 20 ] && break; sleep 0.1; done
[ -f "$EV" ] && [ "$(wc -l <"$EV")" -ge 20 ] || fail "the swarm never reported"
I=(--domain "$DOMAIN")

# ls: every topic, the world, the monitor and 3 robots (on both domains),
# and no problem once discovery is complete. Robots 0 and 1 lose 30% of
# their radio packets, discovery's too: a reader's announcement may take a
# few of Cyclone's retransmission rounds, so ls is asked again (bounded)
# while it still sees a writer without its reader.
for attempt in 1 2 3 4 5; do
  "$INSPECT" ls "${I[@]}" --seconds 3 --json >"$WORK/ls.jsonl" || fail "ls exited $?"
  grep -q '"kind":"problem"' "$WORK/ls.jsonl" || break
done
for t in swarm_frame swarm_motor swarm_status swarm_control swarm_report swarm_robot_stats swarm_lockstep \
         swarm_join swarm_join_reply swarm_gossip; do
  grep -q "\"kind\":\"topic\",\"topic\":\"$t\"" "$WORK/ls.jsonl" || fail "ls lists no topic $t"
done
for role in world monitor; do
  grep -q "\"kind\":\"participant\".*\"role\":\"$role\"" "$WORK/ls.jsonl" || fail "ls lists no $role"
done
for k in 0 1 2; do
  [ "$(grep -c "\"kind\":\"participant\".*\"role\":\"robot\",\"robot\":$k," "$WORK/ls.jsonl")" = 2 ] ||
    fail "ls does not list robot $k on both domains"
done
! grep -q '"kind":"problem"' "$WORK/ls.jsonl" || fail "ls flags problems after $attempt tries: $(grep problem "$WORK/ls.jsonl")"

# echo: reports as the monitor writes them (robot, tick, tau, plants, genome).
"$INSPECT" echo swarm_report "${I[@]}" --count 6 --field robot,tick,tau,plants,genome_id --csv \
  >"$WORK/echo.csv" || fail "echo exited $?"
[ "$(head -1 "$WORK/echo.csv")" = "robot,tick,tau,plants,genome_id" ] || fail "echo header: $(head -1 "$WORK/echo.csv")"
[ "$(wc -l <"$WORK/echo.csv")" = 7 ] || fail "echo printed $(wc -l <"$WORK/echo.csv") lines, want 7"

# hz: one frame per tick, one status per tick.
"$INSPECT" hz "${I[@]}" --seconds 3 --json >"$WORK/hz.jsonl" || fail "hz exited $?"
rate() { grep "\"topic\":\"$1\"" "$WORK/hz.jsonl" | grep -o '"rate_hz":[0-9.e+]*' | cut -d: -f2; }
awk -v f="$(rate swarm_frame)" -v s="$(rate swarm_status)" 'BEGIN { exit !(s > 0 && f > 0.9 * s && f < 1.1 * s) }' ||
  fail "frame rate $(rate swarm_frame) Hz against status rate $(rate swarm_status) Hz"
# The busy topics in bursts by default, the others all the time.
grep '"topic":"swarm_frame"' "$WORK/hz.jsonl" | grep -q '"sampled":true' || fail "swarm_frame not read in bursts"
grep '"topic":"swarm_report"' "$WORK/hz.jsonl" | grep -q '"sampled":false' || fail "swarm_report read in bursts"

# links: 30% +/- 7% lost from robots 0 and 1, under 2% from robot 2.
"$INSPECT" links "${I[@]}" --seconds 6 --json >"$WORK/links.jsonl" || fail "links exited $?"
loss_from() {
  grep "^{\"from\":$1," "$WORK/links.jsonl" | awk -F'[:,]' '
    { for (i = 1; i < NF; i++) { if ($i == "\"received\"") r += $(i + 1); if ($i == "\"lost\"") l += $(i + 1) } }
    END { if (r + l < 50) print "none"; else printf "%.3f\n", l / (r + l) }'
}
for k in 0 1; do
  l=$(loss_from $k)
  awk -v l="$l" 'BEGIN { exit !(l != "none" && l >= 0.23 && l <= 0.37) }' || fail "loss from robot $k: $l, want 0.30 +/- 0.07"
done
l=$(loss_from 2)
awk -v l="$l" 'BEGIN { exit !(l != "none" && l < 0.02) }' || fail "loss from robot 2: $l, want about 0"

# gossip: the overlay is one strongly connected component.
"$INSPECT" gossip "${I[@]}" --seconds 3 --json --dot "$WORK/overlay.dot" >"$WORK/gossip.jsonl" ||
  fail "gossip exited $?"
grep -q '"components":1,' "$WORK/gossip.jsonl" || fail "overlay: $(cat "$WORK/gossip.jsonl")"
grep -q -- "->" "$WORK/overlay.dot" || fail "no edges in the Graphviz file"
grep -q '"new_genomes":' "$WORK/gossip.jsonl" || fail "no spread figures: $(cat "$WORK/gossip.jsonl")"
if command -v dot >/dev/null; then
  "$INSPECT" gossip "${I[@]}" --seconds 2 --png "$WORK/overlay.png" >/dev/null || fail "gossip --png exited $?"
  [ "$(head -c 4 "$WORK/overlay.png" | tail -c 3)" = "PNG" ] || fail "--png wrote no PNG"
fi

# Bad input: clear errors, no hang.
"$INSPECT" echo swarm_nope "${I[@]}" 2>"$WORK/bad.err"; s=$?
[ "$s" = 2 ] && grep -q "topics: swarm_frame" "$WORK/bad.err" || fail "unknown topic: exit $s, $(cat "$WORK/bad.err")"
"$INSPECT" ls --domain 229 --seconds 1 2>"$WORK/none.err"; s=$?
[ "$s" = 1 ] && grep -q "no swarm on domain 229" "$WORK/none.err" || fail "empty domain: exit $s, $(cat "$WORK/none.err")"
"$INSPECT" ls "${I[@]}" --dds-config "$WORK/missing.xml" 2>"$WORK/cfg.err"; s=$?
[ "$s" = 2 ] && grep -q -- "--dds-config $WORK/missing.xml: no such file" "$WORK/cfg.err" || fail "missing config: exit $s"
echo "<CycloneDDS><Domain><General>" >"$WORK/broken.xml"
"$INSPECT" ls "${I[@]}" --seconds 1 --dds-config "$WORK/broken.xml" 2>"$WORK/broken.err"; s=$?
[ "$s" = 1 ] && grep -q "swarm_inspect: dds_create_domain" "$WORK/broken.err" ||
  fail "broken config: exit $s, $(cat "$WORK/broken.err")"

kill -TERM "$WORLD"
wait_pid "$WORLD" 30; status=$?
[ "$status" = 130 ] || fail "the stopped world_server exited $status, not 130 ($(tail -2 "$WORK/world.err"))"
tail -1 "$WORK/world.err" | grep -q "exit 130 (stopped)" || fail "the world's last line: $(tail -1 "$WORK/world.err")"
wait_pid "$MON" 30 || fail "monitor exited $?"
# The echoed reports are the monitor's rows (robot, tick, tau, plants, genome).
tail -n +2 "$WORK/echo.csv" | while IFS=, read -r robot tick tau plants genome; do
  awk -F, -v r="$robot" -v t="$tick" -v a="$tau" -v p="$plants" -v g="$genome" \
    'NR > 1 && $1 == r && $2 == t && $3 == a && $5 == p && $7 == g { found = 1 } END { exit !found }' "$EV" ||
    fail "echoed report robot $robot tick $tick is not the monitor's"
done || exit 1
echo "ok: ls, echo, hz, links (loss $(loss_from 0), $(loss_from 1), $(loss_from 2)), gossip, bad input"
