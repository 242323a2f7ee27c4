#!/usr/bin/env bash
# Starts the distributed swarm: one world_server, N robot_node processes and a
# monitor on one DDS domain (a fresh one unless given), each process logging
# into the run folder. Stops everything on Ctrl-C or when the run ends, leaves
# no process behind, and exits non-zero if any process failed.
set -uo pipefail

usage() {
  cat <<'USAGE'
usage: launch/swarm_launch.sh [options] [-- experiment flags for every process]

  --robots N         robot processes (default 50; also passed as --robots)
  --domain D         DDS domain id of the body (the radio is D+1); default: a
                     fresh random even id in [10, 98] (higher ids use ports
                     in the kernel's ephemeral range, which may be taken)
  --out DIR          run folder (default runs/distributed/<time>)
  --run NAME         the run's name, in every DDS partition of the swarm, so
                     that swarms on one domain never mix (default: a fresh
                     random one, printed at start; letters, digits, _ and -)
  --bin DIR          build folder holding the programs (default: build)
  --lan              use launch/cyclonedds-lan.xml (multicast on a real LAN)
                     instead of the built-in loopback configuration
  --dds-config FILE  any other Cyclone XML configuration
  --multicast        the built-in configuration with multicast on lo (for a lo
                     that has it, such as inside the namespace of --netns)
  --netns            (root) run the swarm in a fresh network namespace whose lo
                     carries multicast (launch/netns.sh), with --multicast;
                     the namespace is deleted at the end. Fastest on one machine
  --radio-loss P     Cyclone drops P per mille of each robot's gossip packets
  --gossip-writers MODE  how robots address gossip: groups (default), all or
                     cache (robot_node --help; docs/distributed.md)
  --gossip-groups G  groups for --gossip-writers groups (default: the
                     newscast cache size)
  --view-hz HZ       the world publishes the arena for watchers (swarm_view,
                     swarm_inspect echo swarm_view) HZ times a second
                     (default 10; 0: never)
  --start-timeout S  the world waits at most S seconds for every robot to be
                     ready (default 120); the robots as long to join and 3/4
                     of it for the radio's discovery, the monitor 180 s more
  --secure           DDS Security: a CA and a certificate per process, the
                     governance and permissions signed (launch/make_security.sh)
                     into <run folder>/security; only these processes join,
                     and only the world may write frames and statuses
  --aslr             keep the kernel's address-space randomisation for every
                     process (the default with --secure). Otherwise they run
                     with one shared layout (setarch -R), which made the
                     swarm 1.3x faster on a 2-core VM (docs/distributed.md,
                     "What limits the speed")
  --no-restart       a robot killed by SIGKILL stays dead (by default it is
                     started again with the same command and resumes from its
                     checkpoint, as a process supervisor would; the
                     experiment's crash entries rely on that: docs/robustness.md)
  --force            the run folder may hold an earlier run: its files are
                     deleted first (without --force such a folder is refused,
                     since its robots would resume from their checkpoints)
  --help             this text
Everything after -- goes to all three programs (e.g. --config FILE --ticks N
--tau 256 --seed 3). Ctrl-C or SIGTERM stops every process (started with & from
a script, bash ignores SIGINT in it: send SIGTERM). Exit status: 0 all
processes succeeded, 1 one failed, 2 bad arguments, 130 stopped.
USAGE
}

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
robots=50
domain=""
run=""
out=""
bin="$root/build"
dds_config=""
radio_loss=0
gossip_writers=groups
gossip_groups=()
start_timeout=120
view_hz=10
multicast=0
netns=""
force=0
secure=0
restart=1
aslr=0
extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --robots) robots="$2"; shift 2 ;;
    --domain) domain="$2"; shift 2 ;;
    --run) run="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    --lan) dds_config="$here/cyclonedds-lan.xml"; shift ;;
    --dds-config) dds_config="$2"; shift 2 ;;
    --radio-loss) radio_loss="$2"; shift 2 ;;
    --gossip-writers) gossip_writers="$2"; shift 2 ;;
    --gossip-groups) gossip_groups=(--gossip-groups "$2"); shift 2 ;;
    --start-timeout) start_timeout="$2"; shift 2 ;;
    --view-hz) view_hz="$2"; shift 2 ;;
    --multicast) multicast=1; shift ;;
    --netns) netns="swarm-$$"; multicast=1; shift ;;
    --force) force=1; shift ;;
    --no-restart) restart=0; shift ;;
    --secure) secure=1; aslr=1; shift ;;
    --aslr) aslr=1; shift ;;
    --help|-h) usage; exit 0 ;;
    --) shift; extra=("$@"); break ;;
    *) echo "swarm_launch: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done
case "$robots" in ''|*[!0-9]*) echo "swarm_launch: --robots takes a number" >&2; exit 2 ;; esac
# The programs take 1..1000 robots (experiment/config.cc); past that the
# world and the monitor refuse at once, and forking the robots is waste.
if [ "${#robots}" -gt 4 ] || [ "$robots" -lt 1 ] || [ "$robots" -gt 1000 ]; then
  echo "swarm_launch: --robots $robots: must be in [1, 1000]" >&2; exit 2
fi
case "$radio_loss" in ''|*[!0-9]*) echo "swarm_launch: --radio-loss $radio_loss: per mille, a whole number in [0, 1000]" >&2; exit 2 ;; esac
if [ "${#radio_loss}" -gt 4 ] || [ "$radio_loss" -gt 1000 ]; then
  echo "swarm_launch: --radio-loss $radio_loss: per mille, a whole number in [0, 1000]" >&2; exit 2
fi
for a in "${extra[@]}"; do
  case "$a" in
    --robots|--robots=*|--domain|--domain=*|--out|--out=*|--run|--run=*)
      echo "swarm_launch: ${a%%=*} after --: give it to the launcher (it passes it to every process)" >&2; exit 2 ;;
  esac
done
case "$start_timeout" in ''|*[!0-9]*) echo "swarm_launch: --start-timeout takes seconds" >&2; exit 2 ;; esac
case "$view_hz" in ''|*[!0-9]*) echo "swarm_launch: --view-hz takes views a second, a whole number (0: never)" >&2; exit 2 ;; esac
case "$gossip_writers" in groups|all|cache) ;; *) echo "swarm_launch: --gossip-writers takes groups, all or cache" >&2; exit 2 ;; esac
# Domain D's ports start at 7400 + 250 D: up to D+1 = 99 they stay below
# Linux's ephemeral ports (32768 on), which any socket may hold (a radio on
# domain 117 once failed to bind 36651, taken by another participant).
if [ -z "$domain" ]; then domain=$(( (RANDOM % 45) * 2 + 10 )); fi
if [ -z "$out" ]; then out="runs/distributed/$(date +%Y%m%d-%H%M%S)"; fi
if [ -z "$run" ]; then run="run-$(od -An -N4 -tx4 /dev/urandom | tr -d ' ')"; fi
case "$run" in *[!A-Za-z0-9_-]*) echo "swarm_launch: --run $run: letters, digits, _ and - only" >&2; exit 2 ;; esac
for p in bin/world_server bin/robot_node bin/monitor; do
  if [ ! -x "$bin/$p" ]; then echo "swarm_launch: $bin/$p not built (bash scripts/build.sh)" >&2; exit 2; fi
done
if [ -d "$out" ] && [ -n "$(ls -A "$out" 2>/dev/null)" ]; then
  if [ $force -eq 0 ]; then
    echo "swarm_launch: $out holds an earlier run (its robots would resume from their checkpoints); --force deletes it, or choose another --out" >&2
    exit 2
  fi
  # Only what a run writes there.
  rm -rf "$out/robots" "$out/logs" "$out/security" "$out"/timeseries.csv "$out"/evaluations.csv* "$out"/summary.json \
         "$out"/monitor_checkpoint.pb "$out"/*.log
fi
mkdir -p "$out/logs"

common=(--robots "$robots" --domain "$domain" --run "$run" --out "$out" "${extra[@]}")
if [ $secure -eq 1 ]; then
  bash "$here/make_security.sh" "$out/security" "$robots" "$domain" ||
    { echo "swarm_launch: cannot make the security folder" >&2; exit 2; }
  common+=(--secure "$out/security")
fi
if [ -n "$dds_config" ]; then common+=(--dds-config "$dds_config"); fi
if [ $multicast -eq 1 ]; then
  if [ -n "$dds_config" ]; then echo "swarm_launch: --multicast/--netns and --dds-config/--lan exclude each other" >&2; exit 2; fi
  common+=(--multicast)
fi
inside=()
if [ -n "$netns" ]; then
  . "$here/netns.sh"
  netns_create "$netns" || { echo "swarm_launch: cannot make network namespace $netns" >&2; exit 2; }
  trap 'netns_delete "$netns"' EXIT
  inside=(ip netns exec "$netns")
fi
# One address-space layout for every process (setarch -R: no randomisation),
# as the children of one fork would have. Why: one process per robot puts 50
# copies of the same code on two cores, switching every few microseconds,
# and with 50 layouts the swarm ran markedly slower (docs/distributed.md,
# "What limits the speed"). Not where the kernel refuses it (a container's
# seccomp profile does): then as they are.
if [ $aslr -eq 0 ]; then
  if setarch "$(uname -m)" -R true 2>/dev/null; then
    inside+=(setarch "$(uname -m)" -R)
  else
    echo "swarm_launch: setarch -R refused here; the programs keep address-space randomisation" >&2
  fi
fi

pids=()
names=()
start() {  # name, command...
  local name="$1"; shift
  "${inside[@]}" "$@" 2>"$out/logs/$name.stderr" &
  pids+=("$!")
  names+=("$name")
}
# A robot under supervision: killed by SIGKILL (exit 137: the experiment's
# crash, or a kill -9), it is started again with the same command unless
# --no-restart; it resumes from its checkpoint (robot_node --help). The
# robot's own pid is in logs/NAME.pid, for stop_all's last resort.
start_robot() {  # name, command...
  local name="$1"; shift
  : >"$out/logs/$name.stderr"
  (
    child=""
    trap '[ -n "$child" ] && kill -TERM "$child" 2>/dev/null; wait "$child"; exit $?' TERM INT
    restarts=0
    while :; do
      "${inside[@]}" "$@" 2>>"$out/logs/$name.stderr" &
      child=$!
      echo "$child" >"$out/logs/$name.pid"
      wait "$child"
      rc=$?
      if [ $rc -ne 137 ] || [ $restart -eq 0 ]; then exit $rc; fi
      restarts=$((restarts + 1))
      echo "swarm_launch: $name was killed (SIGKILL); started again ($restarts)" >>"$out/logs/$name.stderr"
    done
  ) &
  pids+=("$!")
  names+=("$name")
}
stop_all() {
  for pid in "${pids[@]}"; do kill -TERM "$pid" 2>/dev/null; done
  # Bounded: whatever has not exited after 10 s is killed.
  for _ in $(seq 100); do
    local alive=0
    for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
    [ $alive -eq 0 ] && return
    sleep 0.1
  done
  for pid in "${pids[@]}"; do kill -KILL "$pid" 2>/dev/null; done
  for f in "$out"/logs/*.pid; do [ -f "$f" ] && kill -KILL "$(cat "$f")" 2>/dev/null; done
}
interrupted=0
trap 'interrupted=1; stop_all' INT TERM

echo "swarm_launch: $robots robots on DDS domain $domain, run $run${netns:+, in network namespace $netns}, run folder $out" >&2
start monitor "$bin/bin/monitor" "${common[@]}" --start-timeout $((start_timeout + 180))
start world_server "$bin/bin/world_server" "${common[@]}" --start-timeout "$start_timeout" --view-hz "$view_hz"
world_pid="${pids[1]}"
# Not on after a stop request, or once the world or the monitor has failed
# (a bad flag after -- ends them at once).
for i in $(seq 0 $((robots - 1))); do
  [ $interrupted -eq 1 ] && break
  kill -0 "$world_pid" 2>/dev/null && kill -0 "${pids[0]}" 2>/dev/null || break
  start_robot "robot-$i" "$bin/bin/robot_node" "${common[@]}" --id "$i" --radio-loss-permille "$radio_loss" --join-timeout "$start_timeout" \
      --discovery-timeout $((start_timeout * 3 / 4)) \
      --gossip-writers "$gossip_writers" "${gossip_groups[@]}"
done

# The world's progress line is the run's; show it while it runs.
tail -n +1 -f "$out/logs/world_server.stderr" --pid "$world_pid" >&2 &
tail_pid=$!
# Until the world ends. A monitor or robot that fails before it (a bad flag,
# a crash) stops the whole swarm: the world would otherwise wait its start
# timeout for robots that are gone, or run on unwatched.
world_rc=""
early=""
live=("${pids[@]}")
declare -A rcs  # the exit status of each child reaped here
while [ -z "$world_rc" ] && [ $interrupted -eq 0 ]; do
  ended=""
  wait -n -p ended "${live[@]}"
  rc=$?
  [ -z "${ended:-}" ] && continue  # a signal, handled by the trap
  for k in "${!live[@]}"; do [ "${live[$k]}" = "$ended" ] && unset 'live[k]'; done
  rcs[$ended]=$rc
  if [ "$ended" = "$world_pid" ]; then
    world_rc=$rc
  elif [ $rc -ne 0 ]; then
    for k in "${!pids[@]}"; do [ "${pids[$k]}" = "$ended" ] && early="${names[$k]}"; done
    echo "swarm_launch: $early failed (exit $rc) before the world ended: stopping the swarm; see $out/logs/$early.stderr:" >&2
    tail -n 3 "$out/logs/$early.stderr" | sed 's/^/  /' >&2
    stop_all
    wait "$world_pid"; world_rc=$?
  fi
done
[ -z "$world_rc" ] && { wait "$world_pid"; world_rc=$?; }
wait "$tail_pid" 2>/dev/null
# The robots and the monitor exit on the world's last status; wait for them
# (bounded), then make sure nothing is left.
for _ in $(seq 150); do
  alive=0
  for pid in "${pids[@]}"; do kill -0 "$pid" 2>/dev/null && alive=1; done
  [ $alive -eq 0 ] && break
  sleep 0.1
done
stop_all

failed=0
[ -n "$early" ] && failed=1
for k in "${!pids[@]}"; do
  if [ -n "${rcs[${pids[$k]}]:-}" ]; then rc=${rcs[${pids[$k]}]}; else wait "${pids[$k]}" 2>/dev/null; rc=$?; fi
  [ "${names[$k]}" = world_server ] && rc=$world_rc
  # The others were stopped because $early failed: it was said with it.
  if [ -n "$early" ] && [ "${names[$k]}" != "$early" ]; then continue; fi
  if [ $rc -ne 0 ] && [ $interrupted -eq 0 ]; then
    echo "swarm_launch: ${names[$k]} failed (exit $rc), see $out/logs/${names[$k]}.stderr" >&2
    failed=1
  fi
done
tail -n 1 "$out/logs/monitor.stderr" >&2
[ $interrupted -eq 1 ] && exit 130
exit $failed
