# The page in a real browser (Debian's chromium driven by playwright-core,
# page_test.mjs): a replay of a one-process run's view file (50 robots, 150
# plants: frames per second, pause, step, scrub, jump, pixels), the legend
# following --color-by, the bad inputs' messages on the page and in the
# terminal, and a live 5-robot swarm (the poses the world published, and
# the page saying when the swarm has ended, and a recording of it replayed).
# Usage: browser_test.sh BIN DOMAIN SRC SCENARIO (replay | inputs | live).
# Exits 77 (skipped) without node or chromium.
source "$3/tests/multiprocess/lib.sh" "$1" "$2" "$3"
SCENARIO="$4"
HERE="$SRC/tests/view/browser"
CHROMIUM="${CHROMIUM:-/usr/bin/chromium}"
command -v node >/dev/null || { echo "SKIP: no node (the machine's Node.js runs playwright-core)"; exit 77; }
[ -x "$CHROMIUM" ] || { echo "SKIP: no chromium at $CHROMIUM (scripts/install-deps.sh installs Debian's)"; exit 77; }

# playwright-core at the version of package-lock.json, once per build
# folder (the tests run at once share it: flock).
NODE_DIR="$BIN/browser-node"
mkdir -p "$NODE_DIR"
(
  flock 9
  if ! cmp -s "$HERE/package-lock.json" "$NODE_DIR/package-lock.json" || [ ! -d "$NODE_DIR/node_modules/playwright-core" ]; then
    cp "$HERE/package.json" "$HERE/package-lock.json" "$NODE_DIR/"
    (cd "$NODE_DIR" && npm ci --no-audit --no-fund --loglevel=error) >&2 || exit 1
  fi
) 9>"$NODE_DIR.lock" || fail "npm ci of $HERE/package.json failed"
cp "$HERE/page_test.mjs" "$NODE_DIR/"
page_test() { node "$NODE_DIR/page_test.mjs" --screenshot "$WORK/shot-$1.png" --check "$@"; }

# view NAME ARGS...: swarm_view on a free port; sets URL (and VIEW, its pid).
view() {
  local name="$1"; shift
  "$BIN/bin/swarm_view" "$@" --port 0 --quiet >"$WORK/$name.out" 2>"$WORK/$name.err" &
  VIEW=$!
  PIDS+=("$VIEW")
  for _ in $(seq 300); do grep -q "serving http" "$WORK/$name.out" && break; kill -0 "$VIEW" 2>/dev/null || break; sleep 0.1; done
  URL=$(grep -o 'http://[0-9.:]*/' "$WORK/$name.out") || fail "swarm_view $* did not serve: $(cat "$WORK/$name.err")"
}

# A one-process run of season 2 (150 plants) with its arena every 100
# ticks: 201 frames.
one_process_run() {
  "$BIN/bin/swarm_run" --robots 50 --ticks 20000 --seasons 2 --seed 4 --view-every 100 --out "$WORK/run" --quiet \
    >"$WORK/run.out" 2>&1 || fail "swarm_run failed: $(tail -3 "$WORK/run.out")"
}

case "$SCENARIO" in
  replay)
    one_process_run
    view replay "$WORK/run"
    page_test replay --url "$URL" --seek 5000 --jump 12300 || fail "the replay's page check failed"
    kill "$VIEW"
    view colour "$WORK/run" --color-by lineage
    page_test colour --url "$URL" --expect-colour lineage || fail "the legend does not follow --color-by"
    ;;
  inputs)
    one_process_run
    # Garbage, a file of another kind (zstd, but text) and a cut one.
    head -c 3000 /dev/urandom >"$WORK/garbage.pb"
    mkdir -p "$WORK/foreign" && printf 'robot,tick\n0,1\n' | zstd -q -o "$WORK/foreign/view.pb.zst"
    size=$(stat -c %s "$WORK/run/view.pb.zst")
    head -c $((size / 2)) "$WORK/run/view.pb.zst" >"$WORK/cut.pb.zst"
    for f in "$WORK/garbage.pb" "$WORK/foreign" "$WORK/cut.pb.zst"; do
      view bad "$f"
      grep -q "swarm_view: $f" "$WORK/bad.err" || grep -q "swarm_view: .*view.pb" "$WORK/bad.err" ||
        fail "no message in the terminal for $f: $(cat "$WORK/bad.err")"
      why=$(sed -n 's/^swarm_view: //p' "$WORK/bad.err" | head -1 | cut -c1-40)
      page_test status --url "$URL" --expect-state error --expect-text "$why" || fail "the page does not say why $f is refused"
      kill "$VIEW"
    done
    # The port in use: said, and the exit status 1.
    view first "$WORK/run"
    port=${URL##*:}; port=${port%/}
    "$BIN/bin/swarm_view" "$WORK/run" --port "$port" >"$WORK/second.out" 2>"$WORK/second.err" && fail "a second server on port $port started"
    grep -q "in use" "$WORK/second.err" || fail "a port in use is not said: $(cat "$WORK/second.err")"
    # No swarm on the domain: the page waits, and says where.
    view waiting --domain "$DOMAIN"
    page_test status --url "$URL" --expect-state waiting --expect-text "domain $DOMAIN" || fail "the page does not say it waits"
    ;;
  live)
    cat >"$WORK/exp.txtpb" <<CFG
robots: 5
ticks: 100000000
seasons: [2]
seed: 9
tau { fixed: 64 }
output { sample_step: 500 window: 1000 }
CFG
    start_swarm "$WORK/exp.txtpb" "$WORK/live" --quiet
    for i in 0 1 2 3 4; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i; done
    view live --domain "$DOMAIN"
    # What the world publishes, beside the page (both passive readers).
    "$BIN/bin/swarm_inspect" echo swarm_view --domain "$DOMAIN" --json >"$WORK/published.jsonl" 2>"$WORK/echo.err" &
    ECHO=$!
    PIDS+=("$ECHO")
    # And a recording of it, replayed below.
    "$BIN/bin/swarm_inspect" record "$WORK/swarm.rec" --domain "$DOMAIN" --topic swarm_view,swarm_robot_stats \
      2>"$WORK/record.err" &
    RECORD=$!
    PIDS+=("$RECORD")
    # A best-effort reader may miss the very sample the page shows: asked
    # again (bounded) until the tick the page drew is among the published.
    for attempt in 1 2 3 4 5; do
      page_test live --url "$URL" --robots 5 --dump "$WORK/page.json" || fail "the live page check failed"
      node "$HERE/same_poses.cjs" "$WORK/page.json" "$WORK/published.jsonl" >"$WORK/poses.txt"
      rc=$?
      [ $rc = 2 ] || break
    done
    [ $rc = 0 ] || fail "the page's robots are not where the world put them: $(cat "$WORK/poses.txt")"
    cat "$WORK/poses.txt"
    kill "$ECHO"
    # The swarm ends: the page says so and keeps the last state.
    kill "$RECORD"
    wait "$RECORD"
    kill "$WORLD"
    page_test status --url "$URL" --expect-state ended --expect-text "ended" || fail "the page does not say the swarm ended"
    # The recording, replayed: its views as frames, the robots' minds and gossip with them.
    kill "$VIEW"
    view recording "$WORK/swarm.rec"
    page_test status --url "$URL" --expect-state replay --expect-text "replay of $WORK/swarm.rec" ||
      fail "the recording does not replay: $(cat "$WORK/recording.err")"
    page_test colour --url "$URL" --expect-colour tau || fail "the recording's page does not colour by tau, then fitness"
    ;;
  *) fail "unknown scenario $SCENARIO" ;;
esac
echo "PASS: $SCENARIO"
