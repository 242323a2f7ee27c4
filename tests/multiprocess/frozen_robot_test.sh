# A robot that freezes (SIGSTOP) past the deadline is marked absent; thawed
# (SIGCONT), its next motor brings it back and the world waits for it again.
# Its evaluations are neither lost nor duplicated in the monitor's output.
# (Before late motors counted, every later motor of such a robot arrived one
# tick late and was rejected: a swarm whose robots all missed one deadline
# ran on alone.)
source "$(dirname "$0")/lib.sh" "$@"
four_robots 3; FROZEN=$ROBOT3; ev=$EV; log=$WLOG
kill -STOP "$FROZEN"
for _ in $(seq 300); do grep -q "robots present 3/4" "$log" && break; sleep 0.1; done
grep -q "robots present 3/4" "$log" || { kill -CONT "$FROZEN"; fail "the world never marked robot 3 absent"; }
kill -CONT "$FROZEN"
for _ in $(seq 300); do [ "$(grep "robots present" "$log" | tail -1 | grep -c "4/4")" -eq 1 ] && break; sleep 0.1; done
[ "$(grep "robots present" "$log" | tail -1 | grep -c "4/4")" -eq 1 ] || fail "robot 3 did not come back"
wait_pid "$WORLD" 180 || fail "world_server exited $?"
wait_pid "$MON" 30 || fail "monitor exited $?"
for p in "${PIDS[@]}"; do wait_pid "$p" 30 || fail "a robot exited $?"; done
# Whether it comes back through a late motor or an on-time one depends on
# which frame it takes first after the thaw (a race, seen both ways under
# load); tests/world_server/world_node_test.cc checks the late path exactly.
late=$(grep -o "late motors [0-9]*" "$log" | grep -o "[0-9]*$")
# The world waited for robot 3 to the end: it answered nearly every tick.
grep -q "deadlines missed [1-9]" "$log" || fail "no deadline was missed"
dups=$(awk -F, 'NR > 1 {print $1 "," $2}' "$ev" | sort | uniq -d | wc -l)
[ "$dups" -eq 0 ] || fail "$dups duplicated evaluations"
n3=$(awk -F, 'NR > 1 && $1 == 3' "$ev" | wc -l)
said=$(grep -o ": [0-9]* evaluations published" "$WORK/run/robots/robot-3.log" | tail -1 | grep -o "[0-9]*")
[ "$n3" -eq "$said" ] || fail "monitor holds $n3 of robot 3's $said evaluations"
echo "ok: robot 3 frozen, marked absent, back ($late late motors); $n3 evaluations, none lost or duplicated"
