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
# shellcheck source=SCRIPTDIR/../lib.sh
. "$(dirname "$0")/../lib.sh"
root="$(bench_root)"
robots=50; ticks=8000; repeat=3; bin="$root/build"; extra=(); netns=(); dds=(); aslr=()
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) bench_value "$@"; robots="$2"; shift 2 ;;
    --ticks) bench_value "$@"; ticks="$2"; shift 2 ;;
    --repeat) bench_value "$@"; repeat="$2"; shift 2 ;;
    --bin) bench_value "$@"; bin="$2"; shift 2 ;;
    --netns) netns=(ip netns exec "swarm-bench-$$"); shift ;;
    --dds-config) bench_value "$@"; dds=(--dds-config "$2"); shift 2 ;;
    --aslr) aslr=(--aslr); shift ;;
    --help|-h) echo "usage: $0 [--robots N] [--ticks N] [--repeat K] [--bin BUILD] [--netns] [--dds-config FILE] [--aslr] [-- swarm flags]"; exit 0 ;;
    --) shift; extra=("$@"); break ;;
    *) bench_die 2 "unknown option $1" ;;
  esac
done
bench_need_command ddsperf "apt-get install cyclonedds-tools"
bench_work swarm-bench
multicast=()
loopback="file://$root/launch/cyclonedds-loopback.xml"  # ddsperf as the swarm's default
if [ ${#netns[@]} -gt 0 ]; then
  # shellcheck source=SCRIPTDIR/../../launch/netns.sh
  . "$root/launch/netns.sh"
  netns_create "swarm-bench-$$" || exit 2
  bench_on_exit netns_delete "swarm-bench-$$"
  multicast=(--multicast)
  # ddsperf as the swarm runs there: multicast on lo.
  loopback='<CycloneDDS><Domain id="any"><General><Interfaces><NetworkInterface name="lo" multicast="true"/></Interfaces><AllowMulticast>true</AllowMulticast></General></Domain></CycloneDDS>'
fi

# Not called in $(...): ddsperf runs as this shell's child, for the cleanup
# trap to end.
rtt() {  # domain, size: sets rtt_us to the median of ddsperf's per-second 50% round trips, in us
  local d="$1" size="$2" pong
  bench_start env CYCLONEDDS_URI="$loopback" "${netns[@]}" timeout 20 ddsperf -i "$d" -D 6 pong waitset >/dev/null 2>&1
  pong=$BENCH_PID
  bench_run env CYCLONEDDS_URI="$loopback" "${netns[@]}" timeout 20 ddsperf -i "$d" -D 5 ping size "$size" waitset >"$work/ping.$d" 2>&1
  bench_wait "$pong" 2>/dev/null
  rtt_us=$(grep -o ' 50% [0-9.]*us' "$work/ping.$d" | grep -o '[0-9.]*' | bench_median)
}

bench_need_built "$bin" bench/distributed/udp_lockstep bench/distributed/dds_lockstep
rate() { grep -o '[0-9]* ticks/s' | grep -o '[0-9]*' | head -1; }
# The slowest and fastest 10 s of a run. This machine's speed changes within
# one run, by up to 2x between consecutive windows.
span() { sort -n | awk '{a[NR]=$1} END {if (NR) printf "%.0f-%.0f", a[1], a[NR]; else print "?"}'; }
swarm_windows() { bench_windows "$1" | awk '{print $3}' | span; }  # the world's progress lines
bare_windows() {  # dds_lockstep --progress: ticks/s of every second
  tr ' ' '\n' <"$1" | grep -x '[0-9]*' | awk '{s += $1} NR % 10 == 0 {print s / 10; s = 0}' | span
}

echo "robots=$robots ticks=$ticks repetitions=$repeat"
tps_all=(); rtt_all=(); rtt2k_all=(); udp_all=(); bare_all=(); start_all=(); ratio_all=(); gossip_all=(); gratio_all=()
for k in $(seq "$repeat"); do
  base=$(bench_domain 100)
  rtt $((base + 1)) 12; r12=$rtt_us
  rtt $((base + 1)) 2200; r2k=$rtt_us
  bench_run "${netns[@]}" "$bin/bench/distributed/udp_lockstep" --robots "$robots" --ticks $((ticks * 2)) >"$work/udp.out" 2>&1
  udp=$(rate <"$work/udp.out")
  bench_run "${netns[@]}" "$bin/bench/distributed/dds_lockstep" --robots "$robots" --ticks "$ticks" \
      --domain $((base + 1)) --progress "${multicast[@]}" >"$work/bare.out" 2>"$work/bare.progress"
  bare=$(rate <"$work/bare.out")
  bare_w=$(bare_windows "$work/bare.progress")
  bench_run "${netns[@]}" "$bin/bench/distributed/dds_lockstep" --robots "$robots" --ticks "$ticks" \
      --domain $((base + 2)) --gossip "${multicast[@]}" >"$work/gossip.out" 2>"$work/gossip.err"
  gossip=$(rate <"$work/gossip.out")
  out="$work/run$k"
  bench_run "${netns[@]}" "$root/launch/swarm_launch.sh" --bin "$bin" --robots "$robots" --domain "$base" \
      --out "$out" "${dds[@]}" "${multicast[@]}" "${aslr[@]}" -- --ticks "$ticks" --seasons 2 "${extra[@]}" >/dev/null 2>&1
  line=$(bench_world_end "$out")
  tps=$(bench_tps "$out")
  missed=$(echo "$line" | grep -o 'deadlines missed [0-9]*' | grep -o '[0-9]*$')
  start=$(bench_startup "$out")
  swarm_w=$(swarm_windows "$out/world_server.log")
  ratio=$(bench_ratio "${tps:-0}" "${bare:-0}" 2); ratio=${ratio:-?}
  gratio=$(bench_ratio "${tps:-0}" "${gossip:-0}" 2); gratio=${gratio:-?}
  echo "run $k: ${tps:-?} ticks/s (10 s windows ${swarm_w}, deadlines missed ${missed:-?}, start ${start:-?}); bare Cyclone lockstep ${bare:-?} (${bare_w}), with the swarm's gossip ${gossip:-?}, UDP lockstep ${udp:-?} ticks/s; swarm / bare Cyclone ${ratio}, / bare with gossip ${gratio}; ddsperf round trip 50%: ${r12} us (12 B), ${r2k} us (2.2 kB)"
  tps_all+=("${tps:-0}"); rtt_all+=("$r12"); rtt2k_all+=("$r2k"); udp_all+=("${udp:-0}"); bare_all+=("${bare:-0}")
  start_all+=("${start%s}"); ratio_all+=("$ratio"); gossip_all+=("${gossip:-0}"); gratio_all+=("$gratio")
done
echo "median: $(printf '%s\n' "${tps_all[@]}" | bench_median) ticks/s with $robots robot processes" \
     "(swarm / bare Cyclone $(printf '%s\n' "${ratio_all[@]}" | bench_median), / bare with gossip $(printf '%s\n' "${gratio_all[@]}" | bench_median) run by run, start-up $(printf '%s\n' "${start_all[@]}" | bench_median) s);" \
     "bare Cyclone lockstep $(printf '%s\n' "${bare_all[@]}" | bench_median), with the swarm's gossip $(printf '%s\n' "${gossip_all[@]}" | bench_median), UDP lockstep $(printf '%s\n' "${udp_all[@]}" | bench_median) ticks/s;" \
     "ddsperf round trip $(printf '%s\n' "${rtt_all[@]}" | bench_median) us (12 B)," \
     "$(printf '%s\n' "${rtt2k_all[@]}" | bench_median) us (2.2 kB)"
