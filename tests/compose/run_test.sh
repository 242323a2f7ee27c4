# The real thing: the image (built, or reused when up to date), then world,
# monitor and 5 robots scaled by compose, taking free ids, run 20,000 ticks
# on a DDS domain of their own. The monitor's summary.json and
# timeseries.csv in the bind-mounted run folder show 5 robots present and
# gossip delivered; `down` leaves nothing of the project behind (the trap
# in lib.sh checks, also when the test fails). With a third argument
# `secure`, the same run under DDS Security (SWARM_SECURITY): every
# container presents its certificate, each robot replica its own.
source "$(dirname "$0")/lib.sh" "$@"
secure="${3:-}"
build_image
mkdir -p "$WORK/out"
chown "$SWARM_USER" "$WORK/out" 2>/dev/null
if [ "$secure" = secure ]; then
  bash "$SRC/launch/make_security.sh" "$WORK/sec" 5 "$DOMAIN" 2>/dev/null || fail "make_security.sh failed"
  chown -R "$SWARM_USER" "$WORK/sec" 2>/dev/null
  export SWARM_SECURITY="$WORK/sec"
fi
export SWARM_OUT="$WORK/out" SWARM_ROBOTS=5 SWARM_TICKS=20000
start=$(date +%s)
# Bounded: a run that hangs is stopped and fails.
timeout 300 "$COMPOSE" -p "$PROJECT" up --scale robot=5 --exit-code-from world >"$WORK/up.log" 2>&1
rc=$?
echo "up exited $rc after $(( $(date +%s) - start )) s"
if [ $rc -ne 0 ] && grep -q "object has no attribute 'log_stream'" "$WORK/up.log"; then
  # docker-compose 1.29's log printer can crash on a container event it
  # cannot look up (seen once in CI, 2026-12-25, after every robot had
  # printed its done line). That is compose's failure, not the run's: wait
  # (bounded) for the project's containers, then judge the run by its
  # logs and files below.
  echo "docker-compose's log printer crashed; the run is judged by its logs and files" >&2
  for c in $($ENGINE ps -q --filter "label=com.docker.compose.project=$PROJECT"); do timeout 120 $ENGINE wait "$c" >/dev/null; done
  "$COMPOSE" -p "$PROJECT" logs --no-color >>"$WORK/up.log" 2>&1
  rc=0
fi
if [ $rc -ne 0 ]; then
  tail -30 "$WORK/up.log" >&2
  fail "compose up exited $rc"
fi
grep -q "world_server: 20000 ticks" "$WORK/up.log" || fail "no end line of the world in the log"
# compose.sh drew the run a name of its own, and the world is in it.
run=$(sed -n 's/^compose: run \(run-[0-9a-f]*\)$/\1/p' "$WORK/up.log" | head -1)
[ -n "$run" ] || fail "compose.sh named no run"
grep -q "world_server: domain $DOMAIN, run $run" "$WORK/out/world_server.log" ||
  fail "the world is not in run $run: $(grep -m1 "world_server: domain" "$WORK/out/world_server.log")"
sum="$WORK/out/summary.json"
ts="$WORK/out/timeseries.csv"
[ -f "$sum" ] && [ -f "$ts" ] || fail "no summary.json or timeseries.csv in the run folder: $(ls "$WORK/out")"
grep -q '"complete": true' "$sum" || fail "summary not complete"
grep -q '"ticks_done": "20000"' "$sum" || fail "summary: $(grep ticks_done "$sum")"
col() { head -1 "$1" | tr ',' '\n' | grep -nx "$2" | cut -d: -f1; }
present=$(tail -1 "$ts" | cut -d, -f"$(col "$ts" robots_present)")
received=$(awk -F, -v c="$(col "$ts" gossip_received)" 'NR > 1 { s += $c } END { print s + 0 }' "$ts")
fill=$(tail -1 "$ts" | cut -d, -f"$(col "$ts" mean_cache_fill)")
[ "$present" = 5 ] || fail "robots present at the end: $present, not 5"
[ "$received" -gt 0 ] || fail "no gossip delivered"
[ "$fill" = 4 ] || fail "mean cache fill at the end is $fill, not 4 (each robot knows the 4 others)"
# Five robots, five distinct ids, each from the world's free ones.
[ "$(ls "$WORK/out/robots" | grep -c '^robot-[0-4]\.log$')" = 5 ] || fail "robot logs: $(ls "$WORK/out/robots")"
if [ "$secure" = secure ]; then
  [ "$(grep -c "DDS Security on, presenting" "$WORK/up.log")" -ge 7 ] || fail "not every container said it runs secure"
  # Each replica claimed an id of its own and presents that robot's certificate.
  [ "$(grep -o "presenting robot-[0-4] " "$WORK/up.log" | sort -u | wc -l)" = 5 ] ||
    fail "the replicas' certificates: $(grep -o "presenting robot[^ ]*" "$WORK/up.log" | sort | uniq -c)"
fi
echo "ok: 5 robots present, $received gossip messages received, caches full${secure:+ (DDS Security)}"
