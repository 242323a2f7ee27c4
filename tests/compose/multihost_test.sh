# docker/compose.multihost.yaml run as its README instructions say, with
# this machine standing in for every host: the world and the monitor up
# in one compose project (profile world), 3 robots in another (profile
# robots), discovery by unicast to the listed peers (all localhost here, on
# lo: the test's traffic stays on loopback). The run completes with the 3
# robots present. Not a test across hosts.
source "$(dirname "$0")/lib.sh" "$@"
build_image
MH=(-f "$SRC/docker/compose.multihost.yaml")
ROBOTS_PROJECT="${PROJECT}robots"
PROJECTS+=("$ROBOTS_PROJECT")
extra_down() {
  down_project "$PROJECT" "${MH[@]}" --profile world
  down_project "$ROBOTS_PROJECT" "${MH[@]}" --profile robots
}
mkdir -p "$WORK/out"
chown "$SWARM_USER" "$WORK/out" 2>/dev/null
export SWARM_OUT="$WORK/out" SWARM_ROBOTS=3 SWARM_TICKS=20000
export SWARM_PEER_1=localhost SWARM_PEER_2=localhost SWARM_DDS_INTERFACE=lo
"$COMPOSE" "${MH[@]}" -p "$PROJECT" --profile world up -d >"$WORK/world-up.log" 2>&1 ||
  { cat "$WORK/world-up.log" >&2; fail "the world's host did not come up"; }
"$COMPOSE" "${MH[@]}" -p "$ROBOTS_PROJECT" --profile robots up -d --scale robot=3 >"$WORK/robots-up.log" 2>&1 ||
  { cat "$WORK/robots-up.log" >&2; fail "the robots' host did not come up"; }
world=$("$COMPOSE" "${MH[@]}" -p "$PROJECT" --profile world ps -q world)
[ -n "$world" ] || fail "no world container"
# Bounded: the world's container ends within 180 s.
rc=$(timeout 180 $ENGINE wait "$world") || fail "the world still runs after 180 s"
[ "$rc" = 0 ] || { "$COMPOSE" "${MH[@]}" -p "$PROJECT" --profile world logs world >&2; fail "the world exited $rc"; }
ts="$WORK/out/timeseries.csv"
# The monitor writes its summary once it has the world's last status.
for _ in $(seq 300); do [ -f "$WORK/out/summary.json" ] && break; sleep 0.1; done
grep -q '"complete": true' "$WORK/out/summary.json" || fail "summary not complete"
col() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }
present=$(tail -1 "$ts" | cut -d, -f"$(col "$ts" robots_present)")
[ "$present" = 3 ] || fail "robots present at the end: $present, not 3"
grep -q 'MaxAutoParticipantIndex>120<' "$SRC/docker/cyclonedds-peers.xml" || fail "peers file lost its participant indices"
echo "ok: world and monitor in one project, 3 robots in another, unicast to listed peers, run complete"
