# launch/swarm_launch.sh: a run that ends by itself exits 0 and leaves no
# process behind; a run stopped by Ctrl-C (SIGINT to the script) exits 130
# and leaves no process behind either. Its programs share one address-space
# layout.
source "$(dirname "$0")/lib.sh" "$@"
leftovers() { pgrep -f -- "--out $1" | wc -l; }

out="$WORK/ends"
bash "$SRC/launch/swarm_launch.sh" --bin "$BIN" --robots 3 --domain "$DOMAIN" --out "$out" \
    -- --ticks 3000 --seasons 2 >"$WORK/ends.log" 2>&1
rc=$?
[ $rc -eq 0 ] || fail "launch exited $rc: $(tail -3 "$WORK/ends.log")"
[ "$(leftovers "$out")" -eq 0 ] || fail "processes left after a run that ended"
grep -q '"complete": true' "$out/summary.json" || fail "no complete summary"
[ -s "$out/world_server.log" ] && [ -s "$out/robots/robot-2.log" ] || fail "logs missing"

# The same --out again: refused, the first run untouched; with --force a
# fresh run whose robots do not resume the old ones' checkpoints.
sum_before=$(cksum <"$out/summary.json")
bash "$SRC/launch/swarm_launch.sh" --bin "$BIN" --robots 3 --domain "$DOMAIN" --out "$out" \
    -- --ticks 3000 --seasons 2 >"$WORK/again.log" 2>&1
rc=$?
[ $rc -eq 2 ] && grep -q "holds an earlier run" "$WORK/again.log" || fail "a second launch on one --out: exit $rc, $(tail -2 "$WORK/again.log")"
[ "$(cksum <"$out/summary.json")" = "$sum_before" ] || fail "the refused launch changed the first run"
bash "$SRC/launch/swarm_launch.sh" --bin "$BIN" --robots 3 --domain "$DOMAIN" --out "$out" --force \
    -- --ticks 3000 --seasons 2 >"$WORK/forced.log" 2>&1 || fail "--force exited $?: $(tail -3 "$WORK/forced.log")"
! grep -q "resumed from checkpoint" "$out"/robots/robot-*.log || fail "--force: robots resumed the old run's checkpoints"
grep -q '"complete": true' "$out/summary.json" || fail "--force: no complete summary"

out="$WORK/stopped"
# Job control on, so the background script does not start with SIGINT
# ignored (what a non-interactive shell does to its '&' commands); a Ctrl-C
# at a terminal reaches the script the same way.
set -m
bash "$SRC/launch/swarm_launch.sh" --bin "$BIN" --robots 3 --domain "$DOMAIN" --out "$out" \
    -- --ticks 100000000 --seasons 2 >"$WORK/stopped.log" 2>&1 &
LAUNCH=$!
set +m
PIDS+=("$LAUNCH")
# Stop it once the run is under way (the world logs its start).
for _ in $(seq 300); do
  grep -q "starting with" "$out/world_server.log" 2>/dev/null && break
  sleep 0.1
done
grep -q "starting with" "$out/world_server.log" || fail "the swarm never started"
# Every program runs with one address-space layout (setarch -R; --aslr
# keeps the kernel's randomisation): the personality flag ADDR_NO_RANDOMIZE.
# Where the kernel refuses it (a container's seccomp), the script says so.
programs=$(pgrep -f -- "bin/(world_server|robot_node|monitor) .*--out $out")
[ "$(echo "$programs" | wc -w)" -eq 5 ] || fail "expected 5 programs running, found: $programs"
if setarch "$(uname -m)" -R true 2>/dev/null; then
  for pid in $programs; do
    (( 0x$(cat "/proc/$pid/personality") & 0x0040000 )) || fail "process $pid runs with a randomised layout"
  done
else
  grep -q "setarch -R refused here" "$WORK/stopped.log" || fail "setarch -R refused, and the launch script did not say so"
fi
kill -INT "$LAUNCH"
wait_pid "$LAUNCH" 30
rc=$?
[ $rc -eq 130 ] || fail "stopped launch exited $rc, not 130"
[ "$(leftovers "$out")" -eq 0 ] || fail "processes left after Ctrl-C: $(pgrep -af -- "--out $out")"
echo "ok: clean exit 0 and 130, no process left, one layout; a second launch on one --out refused, --force starts afresh"
