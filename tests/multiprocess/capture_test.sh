# The Wireshark recipe of docs/inspect.md works: a short 3-robot run
# captured on lo with tcpdump and decoded with tshark shows DATA
# submessages of each of the swarm's topics (the RTPS dissector names a
# writer's topic from the discovery it saw earlier in the same capture).
# Skipped (77) without tcpdump and tshark (Debian's packages of the names).
source "$(dirname "$0")/lib.sh" "$@"
command -v tcpdump >/dev/null && command -v tshark >/dev/null || { echo "skip: no tcpdump/tshark"; exit 77; }
cat >"$WORK/exp.txtpb" <<CFG
robots: 3
ticks: 6000
seasons: [2]
seed: 5
tau { fixed: 64 }
output { sample_step: 500 window: 1000 evaluations: "all" }
CFG
# -U: each packet written as it comes; -Z root: keep the right to write here.
start tcpdump tcpdump -i lo -U -Z root -w "$WORK/run.pcap" udp; TCPDUMP=$LAST_PID
for _ in $(seq 100); do grep -q "listening on lo" "$WORK/tcpdump.err" && break; sleep 0.1; done
grep -q "listening on lo" "$WORK/tcpdump.err" || fail "tcpdump did not start: $(cat "$WORK/tcpdump.err")"
# swarm_lockstep has no reader in the swarm (a writer without one sends
# nothing): an inspector reads it.
start lockstep "$BIN/bin/swarm_inspect" echo swarm_lockstep --domain "$DOMAIN" --count 1; ECHO=$LAST_PID
start_swarm "$WORK/exp.txtpb" "$WORK/run" --quiet
for i in 0 1 2; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i; done
wait_pid "$WORLD" 120 || fail "world_server exited $?"
wait_pid "$MON" 30 || fail "monitor exited $?"
for k in 0 1 2; do wait_pid "${PIDS[$((k + 4))]}" 30 || fail "robot $k exited $?"; done
wait_pid "$ECHO" 30 || fail "the lockstep echo exited $?"
kill -INT "$TCPDUMP"
wait_pid "$TCPDUMP" 30
# DATA (0x15) from an application writer (entity kind 0x02 keyed, 0x03
# keyless), with the topic the dissector learnt from discovery.
for t in swarm_frame swarm_motor swarm_status swarm_control swarm_report swarm_robot_stats swarm_lockstep \
         swarm_join swarm_join_reply swarm_gossip; do
  n=$(tshark -r "$WORK/run.pcap" -Y "rtps.sm.id == 0x15 && (rtps.sm.wrEntityId.entityKind == 0x02 || \
rtps.sm.wrEntityId.entityKind == 0x03) && rtps.param.topicName == \"$t\"" 2>/dev/null | wc -l)
  [ "$n" -ge 1 ] || fail "no DATA of $t in the capture"
  echo "$t: $n packets with DATA"
done
echo "ok: tshark finds DATA of every topic"
