# launch/swarm_launch.sh --netns (root only; skipped otherwise): the swarm runs
# in a namespace of its own with multicast on lo, gossip fills every cache,
# the run ends with exit 0, and neither a process nor the namespace is left.
source "$(dirname "$0")/lib.sh" "$@"
if [ "$(id -u)" -ne 0 ] || ! command -v ip >/dev/null; then
  echo "skipped: needs root and ip (iproute2)"
  exit 77
fi
before=$(ip netns list | sort)
cat >"$WORK/exp.txtpb" <<CFG
robots: 3
ticks: 3000
seasons: [2]
tau { fixed: 64 }
newscast { period: 20 }
output { sample_step: 500 window: 1000 }
CFG
out="$WORK/netns"
bash "$SRC/launch/swarm_launch.sh" --bin "$BIN" --robots 3 --domain "$DOMAIN" --out "$out" --netns \
    -- --config "$WORK/exp.txtpb" >"$WORK/netns.log" 2>&1
rc=$?
[ $rc -eq 0 ] || fail "launch --netns exited $rc: $(tail -3 "$WORK/netns.log")"
grep -q "in network namespace swarm-" "$WORK/netns.log" || fail "no namespace announced"
[ "$(pgrep -f -- "--out $out" | wc -l)" -eq 0 ] || fail "processes left behind"
[ "$(ip netns list | sort)" = "$before" ] || fail "namespace left behind: $(ip netns list)"
grep -q '"complete": true' "$out/summary.json" || fail "no complete summary"
fill=$(last_fill "$out")
[ "$fill" = 2 ] || fail "mean cache fill at the end is $fill, not 2"
echo "ok: multicast swarm in its own namespace, caches full, nothing left"
