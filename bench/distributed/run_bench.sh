#!/usr/bin/env bash
# End-to-end benchmark of the distributed swarm on this machine: a world
# server, N robot processes (default 50) and a monitor over Cyclone DDS,
# lockstep ticks per second, next to the median round trip of Cyclone's own
# ddsperf ping/pong measured in the same run (the floor of one lockstep tick:
# a tick is a Frame out and N Motors back). Ticks/s count from the first tick,
# once every robot is ready (its radio has discovered the swarm); the time that
# took is printed as "start". Each repetition also runs the same lockstep
# without the swarm: over plain UDP (udp_lockstep, the platform's floor for
# one process per robot) and over bare Cyclone (dds_lockstep, the body
# domain alone), so the swarm's cost splits into the platform's, Cyclone's
# and ours; and over bare Cyclone with the swarm's gossip traffic beside it
# (dds_lockstep --gossip: the same messages, sizes and addressing through
# our radio, without newscast, minds, world or monitor), the middleware's
# cost of the swarm's whole workload. Prints one line per repetition and
# the medians.
# --netns (root) runs ddsperf and the swarm in a fresh network namespace whose
# lo carries multicast (launch/netns.sh), the swarm with --multicast;
# --dds-config FILE gives the swarm another Cyclone configuration; --aslr
# runs its processes with the kernel's address-space randomisation
# (swarm_launch.sh --aslr) instead of one layout for all.
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
robots=50; ticks=8000; repeat=3; bin="$root/build"; extra=(); netns=(); dds=(); aslr=()
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) robots="$2"; shift 2 ;;
    --ticks) ticks="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    --netns) netns=(ip netns exec "swarm-bench-$$"); shift ;;
    --dds-config) dds=(--dds-config "$2"); shift 2 ;;
    --aslr) aslr=(--aslr); shift ;;
    --help|-h) echo "usage: $0 [--robots N] [--ticks N] [--repeat K] [--bin BUILD] [--netns] [--dds-config FILE] [--aslr] [-- swarm flags]"; exit 0 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "unknown option $1" >&2; exit 2 ;;
  esac
done
command -v ddsperf >/dev/null || { echo "ddsperf not found (apt-get install cyclonedds-tools)" >&2; exit 2; }
work="$(mktemp -d /tmp/swarm-bench.XXXXXX)"
trap 'rm -rf "$work"' EXIT
multicast=()
loopback="file://$root/launch/cyclonedds-loopback.xml"  # ddsperf as the swarm's default
if [ ${#netns[@]} -gt 0 ]; then
  . "$root/launch/netns.sh"
  netns_create "swarm-bench-$$" || exit 2
  trap 'rm -rf "$work"; netns_delete "swarm-bench-$$"' EXIT
  multicast=(--multicast)
  # ddsperf as the swarm runs there: multicast on lo.
  loopback='<CycloneDDS><Domain id="any"><General><Interfaces><NetworkInterface name="lo" multicast="true"/></Interfaces><AllowMulticast>true</AllowMulticast></General></Domain></CycloneDDS>'
fi

rtt() {  # domain, size: median of ddsperf's per-second 50% round trips, in us
  local d="$1" size="$2"
  CYCLONEDDS_URI="$loopback" "${netns[@]}" timeout 20 ddsperf -i "$d" -D 6 pong waitset >/dev/null 2>&1 &
  local pong=$!
  CYCLONEDDS_URI="$loopback" "${netns[@]}" timeout 20 ddsperf -i "$d" -D 5 ping size "$size" waitset >"$work/ping.$d" 2>&1
  wait "$pong" 2>/dev/null
  grep -o ' 50% [0-9.]*us' "$work/ping.$d" | grep -o '[0-9.]*' | sort -n |
    awk '{a[NR]=$1} END {if (NR) print a[int((NR+1)/2)]; else print "?"}'
}
median() { sort -n | awk '{a[NR]=$1} END {if (NR) print a[int((NR+1)/2)]; else print "?"}'; }

for p in udp_lockstep dds_lockstep; do
  [ -x "$bin/bench/distributed/$p" ] || { echo "$bin/bench/distributed/$p not built (bash scripts/build.sh)" >&2; exit 2; }
done
rate() { grep -o '[0-9]* ticks/s' | grep -o '[0-9]*' | head -1; }
# The slowest and fastest 10 s of a run. This machine's speed changes within
# one run, by up to 2x between consecutive windows.
span() { sort -n | awk '{a[NR]=$1} END {if (NR) printf "%.0f-%.0f", a[1], a[NR]; else print "?"}'; }
swarm_windows() {  # the world's progress lines: "[date time] [world_server] [info] tick N/M ..."
  grep ' ticks/s ' "$1" | awk '{split($2, t, ":"); s = t[1] * 3600 + t[2] * 60 + t[3];
    split($6, k, "/"); if (NR > 1 && s > ps) print (k[1] - pk) / (s - ps); ps = s; pk = k[1]}' | span
}
bare_windows() {  # dds_lockstep --progress: ticks/s of every second
  tr ' ' '\n' <"$1" | grep -x '[0-9]*' | awk '{s += $1} NR % 10 == 0 {print s / 10; s = 0}' | span
}

echo "robots=$robots ticks=$ticks repetitions=$repeat"
tps_all=(); rtt_all=(); rtt2k_all=(); udp_all=(); bare_all=(); start_all=(); ratio_all=(); gossip_all=(); gratio_all=()
for k in $(seq "$repeat"); do
  base=$(( (RANDOM % 100) * 2 + 20 ))
  r12=$(rtt $((base + 1)) 12)
  r2k=$(rtt $((base + 1)) 2200)
  udp=$("${netns[@]}" "$bin/bench/distributed/udp_lockstep" --robots "$robots" --ticks $((ticks * 2)) 2>&1 | rate)
  bare=$("${netns[@]}" "$bin/bench/distributed/dds_lockstep" --robots "$robots" --ticks "$ticks" \
      --domain $((base + 1)) --progress "${multicast[@]}" 2>"$work/bare.progress" | rate)
  bare_w=$(bare_windows "$work/bare.progress")
  gossip=$("${netns[@]}" "$bin/bench/distributed/dds_lockstep" --robots "$robots" --ticks "$ticks" \
      --domain $((base + 2)) --gossip "${multicast[@]}" 2>"$work/gossip.err" | rate)
  out="$work/run$k"
  "${netns[@]}" "$root/launch/swarm_launch.sh" --bin "$bin" --robots "$robots" --domain "$base" \
      --out "$out" "${dds[@]}" "${multicast[@]}" "${aslr[@]}" -- --ticks "$ticks" --seasons 2 "${extra[@]}" >/dev/null 2>&1
  line=$(grep "ticks in" "$out/logs/world_server.stderr" | tail -1)
  tps=$(echo "$line" | grep -o '([0-9]* ticks/s)' | grep -o '[0-9]*')
  missed=$(echo "$line" | grep -o 'deadlines missed [0-9]*' | grep -o '[0-9]*$')
  start=$(grep -o "robots after [0-9.]*s" "$out/world_server.log" | grep -o "[0-9.]*s$")
  swarm_w=$(swarm_windows "$out/world_server.log")
  ratio=$(awk -v a="${tps:-0}" -v b="${bare:-0}" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "?" }')
  gratio=$(awk -v a="${tps:-0}" -v b="${gossip:-0}" 'BEGIN { if (b > 0) printf "%.2f", a / b; else print "?" }')
  echo "run $k: ${tps:-?} ticks/s (10 s windows ${swarm_w}, deadlines missed ${missed:-?}, start ${start:-?}); bare Cyclone lockstep ${bare:-?} (${bare_w}), with the swarm's gossip ${gossip:-?}, UDP lockstep ${udp:-?} ticks/s; swarm / bare Cyclone ${ratio}, / bare with gossip ${gratio}; ddsperf round trip 50%: ${r12} us (12 B), ${r2k} us (2.2 kB)"
  tps_all+=("${tps:-0}"); rtt_all+=("$r12"); rtt2k_all+=("$r2k"); udp_all+=("${udp:-0}"); bare_all+=("${bare:-0}")
  start_all+=("${start%s}"); ratio_all+=("$ratio"); gossip_all+=("${gossip:-0}"); gratio_all+=("$gratio")
done
echo "median: $(printf '%s\n' "${tps_all[@]}" | median) ticks/s with $robots robot processes" \
     "(swarm / bare Cyclone $(printf '%s\n' "${ratio_all[@]}" | median), / bare with gossip $(printf '%s\n' "${gratio_all[@]}" | median) run by run, start-up $(printf '%s\n' "${start_all[@]}" | median) s);" \
     "bare Cyclone lockstep $(printf '%s\n' "${bare_all[@]}" | median), with the swarm's gossip $(printf '%s\n' "${gossip_all[@]}" | median), UDP lockstep $(printf '%s\n' "${udp_all[@]}" | median) ticks/s;" \
     "ddsperf round trip $(printf '%s\n' "${rtt_all[@]}" | median) us (12 B)," \
     "$(printf '%s\n' "${rtt2k_all[@]}" | median) us (2.2 kB)"
