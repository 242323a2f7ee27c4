#!/usr/bin/env bash
# A long live watch (issue 30): a 50-robot swarm, swarm_view attached, and
# the page open in Debian's chromium (tests/view/browser/page_test.mjs
# --check soak) for --minutes M. Every 30 s a line: the page's JS heap, its
# painting rate (frames/s), the frames it received, and swarm_view's
# resident memory. Bounded memory shows as flat columns.
# Needs the browser test's npm packages: ctest -R Browser once (build/browser-node).
set -uo pipefail
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
robots=50; minutes=10; bin="$(bench_root)/build"
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) bench_value "$@"; robots="$2"; shift 2 ;;
    --minutes) bench_value "$@"; minutes="$2"; shift 2 ;;
    --bin) bench_value "$@"; bin="$2"; shift 2 ;;
    --help|-h) echo "usage: $0 [--robots N] [--minutes M] [--bin BUILD]"; exit 0 ;;
    *) bench_die 2 "unknown option $1" ;;
  esac
done
bench_need_built "$bin/bin" world_server robot_node monitor swarm_view
[ -d "$bin/browser-node/node_modules/playwright-core" ] || bench_die 2 "no $bin/browser-node: run ctest -R Browser first"
bench_work swarm-view-soak
domain=$(bench_domain 90)
bench_start "$(bench_root)/launch/swarm_launch.sh" --bin "$bin" --robots "$robots" --domain "$domain" --out "$work/run" \
  -- --ticks 1000000000 >"$work/launch.log" 2>&1
bench_start "$bin/bin/swarm_view" --domain "$domain" --port 0 --quiet >"$work/view.out" 2>"$work/view.err"
view=$BENCH_PID
for _ in $(seq 100); do grep -q "serving http" "$work/view.out" && break; sleep 0.1; done
url=$(grep -o 'http://[0-9.:]*/' "$work/view.out") || bench_die 1 "swarm_view did not serve: $(cat "$work/view.err")"
echo "robots=$robots minutes=$minutes domain=$domain $url"
# Run from the packages' folder (page_test.mjs finds playwright-core there).
cd "$bin/browser-node" || bench_die 1 "no $bin/browser-node"
bench_start node "$(bench_root)/tests/view/browser/page_test.mjs" --url "$url" --check soak --minutes "$minutes" --timeout-s 180 \
  >"$work/soak.jsonl"
soak=$BENCH_PID
printf "%6s %9s %6s %8s %10s\n" "s" "heap_MB" "fps" "frames" "server_MB"
shown=0
while kill -0 "$soak" 2>/dev/null; do
  sleep 1
  lines=$(wc -l <"$work/soak.jsonl")
  while [ "$shown" -lt "$lines" ]; do
    shown=$((shown + 1))
    line=$(sed -n "${shown}p" "$work/soak.jsonl")
    case "$line" in *'"check":"soak"'*) ;; *) echo "$line"; continue ;; esac
    rss=$(awk '/VmRSS/ { printf "%.1f", $2 / 1024 }' "$(printf '/proc/%s/status' "$view")" 2>/dev/null)
    echo "$line" | awk -v rss="$rss" -F'[:,}]' '{ for (i = 1; i < NF; i++) v[$i] = $(i + 1) }
      END { printf "%6s %9s %6s %8s %10s\n", v["\"s\""], v["\"heap_mb\""], v["\"fps\""], v["\"frames\""], rss }'
  done
done
bench_wait "$soak" || bench_die 1 "the page's soak check failed: $(tail -3 "$work/soak.jsonl")"
