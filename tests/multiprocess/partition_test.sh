# A partition of the radio over DDS (the experiment's radio { partition },
# applied by each robot's FaultyRadio around its DdsRadio): while it lasts
# the overlay splits into the two groups; after it heals it is one component
# again; summary.json counts the messages the partition dropped.
source "$(dirname "$0")/lib.sh" "$@"
cat >"$WORK/exp.txtpb" <<CFG
robots: 6
ticks: 20000
seasons: [2]
seed: 5
tau { fixed: 64 }
newscast { period: 20 }
output { sample_step: 500 window: 1000 evaluations: "none" }
radio { partition { groups: 2 from_tick: 4000 to_tick: 12000 } }
CFG
start_swarm "$WORK/exp.txtpb" "$WORK/run" --quiet --deadline-ms 10000
for i in 0 1 2 3 4 5; do start "robot$i" "$BIN/bin/robot_node" "${ARGS[@]}" --id $i; done
wait_pid "$WORLD" 180 || fail "world_server exited $? ($(cat "$WORK/world.err"))"
wait_pid "$MON" 30 || fail "monitor exited $?"
for k in 0 1 2 3 4 5; do wait_pid "${PIDS[$((k + 2))]}" 30 || fail "robot $k exited $? ($(tail -n 2 "$WORK/robot$k.err"))"; done
ts="$WORK/run/timeseries.csv"
c=$(col "$ts" overlay_components); l=$(col "$ts" overlay_largest)
# Before: connected. Items from across the split age out (max_item_age 3000
# ticks): from tick 8,000 to the heal, two components of 3. From 2,000
# ticks after the heal (100 exchange periods): connected again.
read -r before split_n split_ok after_n after_ok < <(awk -F, -v c="$c" -v l="$l" '
  NR > 1 && $1 >= 2000 && $1 < 4000 { b += ($c == 1) }
  NR > 1 && $1 >= 8000 && $1 < 12000 { sn++; so += ($c == 2 && $l == 3) }
  NR > 1 && $1 >= 14000 { an++; ao += ($c == 1) }
  END { print b + 0, sn + 0, so + 0, an + 0, ao + 0 }' "$ts")
[ "$before" -ge 3 ] || fail "not connected before the partition ($before samples)"
[ "$split_n" -ge 6 ] && [ "$split_ok" = "$split_n" ] || fail "split in $split_ok of $split_n samples during the partition"
[ "$after_n" -ge 8 ] && [ "$after_ok" = "$after_n" ] || fail "connected in $after_ok of $after_n samples after the heal"
faults=$(sed -n '/"radio_faults"/,/}/p' "$WORK/run/summary.json")
dropped=$(grep -o '"dropped_partition": *"*[0-9]*' <<<"$faults" | grep -o '[0-9]*$')
sent=$(grep -o '"sent": *"*[0-9]*' <<<"$faults" | grep -o '[0-9]*$')
[ -n "$dropped" ] && [ "$dropped" -gt 0 ] || fail "summary.json counts no message dropped by the partition"
echo "ok: split in $split_ok of $split_n samples, connected again in $after_ok of $after_n; the partition dropped $dropped of $sent messages"
