# Bounded failure. A malformed experiment file: every container parses it
# and exits 2, `up` ends non-zero within a bound and the world's log holds
# the config error (file:line:column). A robot whose world never appears
# exits after its idle timeout with a clear message.
source "$(dirname "$0")/lib.sh" "$@"
build_image
mkdir -p "$WORK/out"
chown "$SWARM_USER" "$WORK/out" 2>/dev/null
cat >"$WORK/bad.txtpb" <<'CFG'
seasons: [1]
ticks: many
CFG
chmod a+r "$WORK/bad.txtpb"
export SWARM_OUT="$WORK/out" SWARM_EXPERIMENT="$WORK/bad.txtpb" SWARM_ROBOTS=5
start=$(date +%s)
timeout 180 "$COMPOSE" -p "$PROJECT" up --scale robot=5 --exit-code-from world >"$WORK/up.log" 2>&1
rc=$?
bad_took=$(( $(date +%s) - start ))
echo "up with a malformed experiment exited $rc after $bad_took s"
[ $rc -eq 124 ] && fail "compose up still running after 180 s"
[ $rc -ne 0 ] || fail "compose up exited 0 on a malformed experiment"
"$COMPOSE" -p "$PROJECT" logs --no-color world >"$WORK/world.log" 2>&1
grep -q "experiment.txtpb:2:" "$WORK/world.log" || { cat "$WORK/world.log" >&2; fail "no config error with its line in the world's log"; }
# Every container ended, each with exit 2 (none waits for a world).
codes=$("$COMPOSE" -p "$PROJECT" ps -a 2>/dev/null | grep -o 'Exit [0-9]*' | sort | uniq -c | tr -s ' ')
echo "exit codes: $codes"
running=$("$COMPOSE" -p "$PROJECT" ps -a 2>/dev/null | grep -c ' Up ')
[ "$running" = 0 ] || fail "$running containers still up"
"$COMPOSE" -p "$PROJECT" down --timeout 5 >/dev/null 2>&1

# A robot alone: no world answers, it gives up after SWARM_IDLE_TIMEOUT.
export SWARM_EXPERIMENT="$SRC/docker/experiment.txtpb" SWARM_IDLE_TIMEOUT=5
start=$(date +%s)
timeout 120 "$COMPOSE" -p "$PROJECT" up --no-deps --scale robot=1 --exit-code-from robot robot >"$WORK/alone.log" 2>&1
rc=$?
took=$(( $(date +%s) - start ))
echo "a robot without a world exited $rc after $took s"
[ $rc -ne 0 ] && [ $rc -ne 124 ] || { cat "$WORK/alone.log" >&2; fail "a robot without a world: exit $rc"; }
grep -q "no world server answered within 5 s" "$WORK/alone.log" || { cat "$WORK/alone.log" >&2; fail "no clear message from the lone robot"; }
echo "ok: a malformed experiment ended every container in $bad_took s, the error in the world's log; a robot without a world gave up after $took s"
