# Half the radio's packets lost on the wire (Cyclone's XmitLossiness on every
# robot): gossip still gets through and the overlay stays one strongly
# connected component (docs/robustness.md) in nearly every sample.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$WORK/exp.txtpb" <<CFG
robots: 5
ticks: 20000
seasons: [2]
seed: 8
tau { fixed: 64 }
newscast { period: 20 }
output { sample_step: 500 window: 1000 evaluations: "none" }
CFG
start_swarm "$WORK/exp.txtpb" "$WORK/run" --quiet --deadline-ms 10000
for i in 0 1 2 3 4; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i --radio-loss-permille 500; done
wait_pid "$WORLD" 180 || fail "world_server exited $? ($(cat "$WORK/world.err"))"
wait_pid "$MON" 30 || fail "monitor exited $?"
for k in 0 1 2 3 4; do wait_pid "${PIDS[$((k + 2))]}" 30 || fail "robot $k exited $? ($(tail -n 2 "$WORK/robot$k.err"))"; done
ts="$WORK/run/timeseries.csv"
c=$(col "$ts" overlay_components); s=$(col "$ts" gossip_sent); r=$(col "$ts" gossip_received)
# From tick 2,000 on (caches have filled by then), at least 90% of the samples
# connected; and about half of what was sent received.
read -r total connected sent received < <(awk -F, -v c="$c" -v s="$s" -v r="$r" \
  'NR > 1 && $1 >= 2000 { n++; if ($c == 1) k++; sent = $s; recv = $r } END { print n, k, sent, recv }' "$ts")
[ "$total" -ge 30 ] || fail "only $total samples"
[ $((connected * 10)) -ge $((total * 9)) ] || fail "connected in $connected of $total samples"
# Sent counts requests and replies; a lost request draws no reply, so the
# ratio is below one half. Between 15% and 75% received means lossy, not dead.
[ $((received * 100)) -ge $((sent * 15)) ] && [ $((received * 100)) -le $((sent * 75)) ] ||
  fail "received $received of $sent gossip messages"
echo "ok: at 50% radio loss, connected in $connected of $total samples; $received of $sent messages received"
