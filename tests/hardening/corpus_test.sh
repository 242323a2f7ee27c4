# Issue 17's corpus of bad inputs, as a careless or hostile user gives them:
# experiment files, flags, run folders and checkpoints, to every program that
# takes them. Each must be refused with its exit status and a message
# naming what is wrong, within a bound: no crash, no hang, no silent
# acceptance, no vague error. Rogue DDS samples and kills of each process
# have their multi-process tests (tests/multiprocess/rogue_test.sh,
# secure_test.sh, world_killed_test.sh, monitor_restart_test.sh,
# kill_restart_test.sh, crash_restart_test.sh); this corpus counts them
# too, by name.
# Usage: corpus_test.sh BIN SRC
set -u
BIN="$1/bin"; SRC="$2"
BAD="$SRC/tests/experiment/bad_configs"
W="$(mktemp -d /tmp/swarm-corpus.XXXXXX)"
trap 'rm -rf "$W"' EXIT
n=0; crashes=0; hangs=0; silent=0; vague=0; wrong=0
# want STATUS "SUBSTRING" PROGRAM ARGS...: PROGRAM must exit STATUS within
# 20 s with SUBSTRING on stderr.
want() {
  local status="$1" text="$2"; shift 2
  n=$((n + 1))
  timeout -s KILL 20 "$@" >"$W/out" 2>"$W/err" </dev/null
  local rc=$?
  local what="$*"
  if [ $rc -eq 137 ] || [ $rc -eq 124 ]; then
    hangs=$((hangs + 1)); echo "HANG: $what" >&2
  elif [ $rc -ge 128 ] && [ $rc -ne 130 ]; then
    crashes=$((crashes + 1)); echo "CRASH ($rc): $what: $(tail -2 "$W/err")" >&2
  elif [ $rc -eq 0 ] && [ "$status" -ne 0 ]; then
    silent=$((silent + 1)); echo "ACCEPTED: $what" >&2
  elif [ $rc -ne "$status" ]; then
    wrong=$((wrong + 1)); echo "EXIT $rc, not $status: $what: $(tail -2 "$W/err")" >&2
  elif ! grep -qF -- "$text" "$W/err"; then
    vague=$((vague + 1)); echo "VAGUE (no '$text'): $what: $(tail -2 "$W/err")" >&2
  fi
}

# --- experiment files: every file of the corpus, to each program that reads one.
# Its first line says the line, field and reason; the message must name the
# file and the reason.
# A corpus that moved must not pass as an empty one.
compgen -G "$BAD/*.txtpb" >/dev/null || { echo "FAIL: no experiment files in $BAD" >&2; exit 1; }
for f in "$BAD"/*.txtpb; do
  reason=$(head -1 "$f" | awk -F'|' '{print $3}' | sed 's/^ *//; s/ *$//')
  for p in swarm_run world_server robot_node monitor; do
    want 2 "$reason" "$BIN/$p" --config "$f" --out "$W/never"
  done
done
# Files that are no experiment at all.
mkdir -p "$W/dir"
head -c 2000000 /dev/zero | tr '\0' 'x' >"$W/huge.txtpb"
printf 'robots: 5\nname: "\xff\xfe"\n' >"$W/utf8.txtpb"
printf 'name: "%s"\n' "$(head -c 5000 /dev/zero | tr '\0' a)" >"$W/longname.txtpb"
for p in swarm_run world_server monitor; do
  want 2 "a folder" "$BIN/$p" --config "$W/dir"
  want 2 "no such file" "$BIN/$p" --config "$W/missing.txtpb"
  want 2 "may hold at most 1048576" "$BIN/$p" --config "$W/huge.txtpb"
  want 2 "name" "$BIN/$p" --config "$W/utf8.txtpb"
  want 2 "name" "$BIN/$p" --config "$W/longname.txtpb"
  want 2 "not a regular file" "$BIN/$p" --config /dev/zero
done

# --- flags.
for p in swarm_run world_server robot_node monitor swarm_sweep swarm_report swarm_inspect; do
  want 2 "--no-such-flag" "$BIN/$p" --no-such-flag
done
for p in swarm_run world_server robot_node monitor; do
  want 2 "--ticks" "$BIN/$p" --ticks -5
  want 2 "--ticks" "$BIN/$p" --ticks 1e3
  want 2 "--robots" "$BIN/$p" --robots 0
  want 2 "--tau" "$BIN/$p" --tau 0
  want 2 "--seed" "$BIN/$p" --seed seven
  want 2 "--seasons" "$BIN/$p" --seasons 1,4
done
for p in world_server robot_node monitor; do
  want 2 "--domain" "$BIN/$p" --domain 300
  want 2 "--run 'a*b' may hold only" "$BIN/$p" --run 'a*b'
done
want 2 "--domain" "$BIN/swarm_inspect" ls --domain 300
want 2 "--run 'r.1' may hold only" "$BIN/swarm_inspect" ls --run r.1
want 1 "File name too long" "$BIN/swarm_run" --ticks 100 --out "$(head -c 300 /dev/zero | tr '\0' d)/x/$(head -c 300 /dev/zero | tr '\0' e)"
want 2 "--deadline-ms" "$BIN/world_server" --deadline-ms 0
# One message per flag, naming the flag, its range and the value (issue 33).
want 2 "--checkpoint-every must be a whole number in [1, 1000000000] evaluations, got '0'" "$BIN/robot_node" --checkpoint-every 0
want 2 "--radio-loss-permille must be a whole number in [0, 1000] per mille, got '5000'" "$BIN/robot_node" --radio-loss-permille 5000
want 2 "--join-timeout must be a whole number in [1, 1000000] seconds, got '0'" "$BIN/robot_node" --join-timeout 0
want 2 "--view-hz must be a whole number in [0, 1000] views a second, got '2000'" "$BIN/world_server" --view-hz 2000
want 2 "--start-timeout must be a whole number in [1, 1000000] seconds, got 'soon'" "$BIN/monitor" --start-timeout soon
want 2 "--bin-ticks must be a whole number" "$BIN/swarm_report" --spread "$W/none" --bin-ticks 0
# A world that no robot joins fails rather than run a swarm of none
# (domain 94: this test's own).
want 1 "no robot joined within 1 s" "$BIN/world_server" --start-timeout 1 --robots 2 --domain 94 --out "$W/alone" --quiet
want 2 "--idle-timeout" "$BIN/monitor" --idle-timeout 0
want 2 "--id" "$BIN/robot_node" --id 5000 --robots 5
want 2 "--gossip-groups" "$BIN/robot_node" --gossip-groups 0 --robots 5
want 2 "--gossip-writers" "$BIN/robot_node" --gossip-writers some --robots 5
mkdir -p "$W/nosec"
for p in world_server robot_node monitor swarm_inspect; do
  args=(--secure "$W/nosec"); [ $p = swarm_inspect ] && args=(ls "${args[@]}")
  want 2 "launch/make_security.sh" "$BIN/$p" "${args[@]}"
done
want 2 "usage: make_security.sh" bash "$SRC/launch/make_security.sh" "$W/sec"
want 2 "whole numbers" bash "$SRC/launch/make_security.sh" "$W/sec" five 10
want 2 "unknown command" "$BIN/swarm_inspect" peek
want 2 "unknown topic" "$BIN/swarm_inspect" echo swarm_motors
want 2 "--seconds" "$BIN/swarm_inspect" hz --seconds 0
want 2 "--seeds" "$BIN/swarm_sweep" --out "$W/sweep" --seeds 5-1
want 2 "--taus" "$BIN/swarm_sweep" --out "$W/sweep" --taus 0
want 1 "$W/none" "$BIN/swarm_report" --runs "$W/none" --out "$W/report"
V="$BIN/swarm_view"
want 2 "no such file or folder" "$V" peek
want 2 "--port" "$V" "$W/ok" --port 70000
want 2 "--bind" "$V" "$W/ok" --bind "127.0.0.1:80"
want 2 "--color-by" "$V" "$W/ok" --color-by plants
want 2 "--memory" "$V" "$W/ok" --memory 0
want 2 "--domain is for a live swarm" "$V" "$W/ok" --domain 3
want 2 "one SOURCE" "$V" "$W/ok" "$W/ok"
want 2 "--no-such-flag" "$V" render "$W/ok" --png "$W/v.png" --no-such-flag
want 2 "--png FILE or --mp4 FILE" "$V" render "$W/ok"
want 2 "--size" "$V" render "$W/ok" --png "$W/v.png" --size 10x10
want 2 "--color-by" "$V" render "$W/ok" --png "$W/v.png" --color-by plants
want 2 "--speed" "$V" render "$W/ok" --mp4 "$W/v.mp4" --speed 0
want 2 "--tick is for --png" "$V" render "$W/ok" --mp4 "$W/v.mp4" --tick 5
want 2 "no folder" "$V" render "$W/ok" --png "$W/nowhere/v.png"

# Inputs that read forever or block (issue 33): a device or a FIFO as a
# configuration, a recording or a view.
mkfifo "$W/fifo"
for p in world_server robot_node monitor; do
  want 2 "--dds-config /dev/zero: is not a regular file" "$BIN/$p" --dds-config /dev/zero
  want 2 "--dds-config $W/fifo: is not a regular file" "$BIN/$p" --dds-config "$W/fifo"
done
want 2 "--dds-config /dev/zero: is not a regular file" "$BIN/swarm_inspect" ls --dds-config /dev/zero
want 2 "$W/fifo: is not a regular file" "$BIN/swarm_inspect" replay "$W/fifo" --domain 94
want 1 "$W/fifo: is not a regular file" "$BIN/swarm_view" render "$W/fifo" --png "$W/v.png"
# A log or run folder that cannot be written is refused at start, not
# warned about while the run goes on.
for p in world_server monitor; do
  want 2 "cannot write the log /proc/nope.log" "$BIN/$p" --log /proc/nope.log --domain 94
done
want 2 "/proc/nope: cannot create folder" "$BIN/robot_node" --log /proc/nope/r.log --domain 94
want 2 "/proc/nope/robots: cannot create folder" "$BIN/robot_node" --out /proc/nope --domain 94
# The launcher: what no program takes is refused before anything starts,
# and a robot that fails at once stops the swarm (not the world's start
# timeout later).
L=(bash "$SRC/launch/swarm_launch.sh" --bin "$(dirname "$BIN")")
want 2 "--robots 100000: must be in [1, 1000]" "${L[@]}" --robots 100000 --out "$W/l1"
want 2 "--radio-loss 5000: per mille" "${L[@]}" --robots 2 --radio-loss 5000 --out "$W/l2"
want 2 "--robots after --" "${L[@]}" --robots 2 --out "$W/l3" -- --robots 3
want 2 "--run after --" "${L[@]}" --robots 2 --out "$W/l5" -- --run x
want 2 "--run a?: letters, digits" "${L[@]}" --robots 2 --out "$W/l6" --run 'a?'
want 1 "robot-0 failed (exit 2) before the world ended" "${L[@]}" --robots 1 --domain 94 --out "$W/l4" \
  --gossip-groups 0 -- --ticks 1000

# --- run folders and checkpoints: a small finished run, then its folder
# and checkpoint spoiled in every way we know.
"$BIN/swarm_run" --ticks 20000 --robots 5 --view-every 1000 --quiet --out "$W/ok" 2>"$W/ok.err" </dev/null ||
  { echo "FAIL: the reference run failed: $(tail -2 "$W/ok.err")" >&2; exit 1; }
# spoil NAME: a copy of the run folder, W/NAME, as a run stopped at its
# last checkpoint (no summary yet): --resume reads the checkpoint.
spoil() {
  rm -rf "$W/$1"; cp -r "$W/ok" "$W/$1"; rm -f "$W/$1/summary.json"
}
spoil again; want 2 "--force" "$BIN/swarm_run" --ticks 20000 --robots 5 --out "$W/again"
spoil csvs; rm -f "$W/csvs/checkpoint.pb" "$W/csvs/summary.json"
want 2 "--force" "$BIN/swarm_run" --ticks 20000 --robots 5 --out "$W/csvs"
for bits in 1 3 40; do
  spoil flip$bits
  python3 - "$W/flip$bits/checkpoint.pb" "$bits" <<'PY'
import sys, random
p, k = sys.argv[1], int(sys.argv[2]); b = bytearray(open(p, 'rb').read()); r = random.Random(k)
for _ in range(k):
    i = r.randrange(len(b)); b[i] ^= 1 << r.randrange(8)
open(p, 'wb').write(b)
PY
  want 1 "checkpoint" "$BIN/swarm_run" --ticks 20000 --robots 5 --resume --out "$W/flip$bits"
done
spoil cut; truncate -s 100 "$W/cut/checkpoint.pb"
want 1 "checkpoint" "$BIN/swarm_run" --ticks 20000 --robots 5 --resume --out "$W/cut"
spoil empty; : >"$W/empty/checkpoint.pb"
want 1 "checkpoint" "$BIN/swarm_run" --ticks 20000 --robots 5 --resume --out "$W/empty"
spoil other; want 2 "" "$BIN/swarm_run" --ticks 20000 --robots 6 --resume --out "$W/other"
spoil notdir; rm -rf "$W/notdir"; echo x >"$W/notdir"
want 1 "Not a directory" "$BIN/swarm_run" --ticks 100 --out "$W/notdir"
# The view file (the reference run writes one), spoiled for swarm_view.
want 2 "--robot 5" "$V" render "$W/ok" --png "$W/v.png" --robot 5
want 2 "no frame of the file" "$V" render "$W/ok" --mp4 "$W/v.mp4" --from 30000
spoil noview; rm -f "$W/noview/view.pb.zst"; want 1 "no such file" "$V" render "$W/noview" --png "$W/v.png"
spoil vcut; truncate -s 3000 "$W/vcut/view.pb.zst"; want 1 "ends inside a zstd frame" "$V" render "$W/vcut" --png "$W/v.png"
spoil vjunk; head -c 5000 /dev/urandom >"$W/vjunk/view.pb.zst"; want 1 "not a swarm view file" "$V" render "$W/vjunk" --png "$W/v.png"
spoil vtext; rm -f "$W/vtext/view.pb.zst"; echo "robots: 5" >"$W/vtext/view.pb"; want 1 "view.pb" "$V" render "$W/vtext" --png "$W/v.png"

# --- hostile traffic and kills: counted by their own tests (see above).
multiprocess=(rogue:frame-ahead rogue:frame-near-2^64 rogue:finished-ahead rogue:report-past-run
  rogue:report-ahead rogue:report-fitness rogue:genome-fitness kill:world kill:monitor kill:robot
  kill:2-of-8-robots stop:robot stop:world kill:monitor-3-times stop:4-ways two-runs-one-domain
  secure:no-certificate secure:another-ca secure:robot-cert-in-another-partition
  secure:robot-cert-report-for-another secure:robot-cert-join-for-another
  secure:robot-cert-motor-for-another secure:robot-cert-gossip-as-another secure:robot-cert-finished)

echo "corpus: $n inputs here and ${#multiprocess[@]} in the multi-process tests; $crashes crashes, $hangs hangs, $silent accepted, $wrong with another exit status, $vague vague"
[ $((crashes + hangs + silent + wrong + vague)) -eq 0 ]
