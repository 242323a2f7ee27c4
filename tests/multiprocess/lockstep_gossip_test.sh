# dds_lockstep --gossip, run_bench.sh's bare lockstep with the swarm's gossip
# traffic beside it: it runs to its end, and every robot's radio sent and
# received gossip and dropped none (a benchmark whose traffic went missing
# would measure the bare lockstep under another name).
source "$(dirname "$0")/lib.sh" "$@"
timeout 120 "$BIN/bench/distributed/dds_lockstep" --robots 4 --ticks 2000 --domain "$DOMAIN" --gossip \
  >"$WORK/lockstep.out" 2>"$WORK/lockstep.err" || fail "dds_lockstep --gossip exited $?"
grep -q "^dds_lockstep: 4 robots, 2000 ticks in .* ticks/s" "$WORK/lockstep.out" ||
  fail "no result: $(cat "$WORK/lockstep.out")"
lines=$(grep -c "^dds_lockstep robot [0-3]: [1-9][0-9]* sent, [1-9][0-9]* received; dropped 0 queue full, 0 undecodable, 0 foreign" \
  "$WORK/lockstep.err")
[ "$lines" = 4 ] || fail "$lines of 4 robots sent, received and dropped nothing"
# Each robot starts an exchange every 100 ticks and answers every request:
# about 2 x 4 x 20 messages; only those still in flight at the end are not
# received.
read -r sent received < <(grep -o "[0-9]* sent, [0-9]* received" "$WORK/lockstep.err" |
  awk '{s += $1; r += $3} END {print s, r}')
[ "$sent" -ge 120 ] && [ "$received" -ge $((sent - 8)) ] || fail "$sent sent, $received received"
echo "ok: $sent sent, $received received"
