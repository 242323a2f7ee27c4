# Network namespaces whose loopback carries multicast (sourced by
# launch/swarm_launch.sh and bench/distributed/run_bench.sh). Needs root.
# Inside one, a swarm started with --multicast sends each Frame as one
# multicast datagram instead of one unicast per robot, and discovers without
# a peer list; it is also cut off from every other swarm on the machine.

# netns_create NAME: makes NAME with lo up, multicast on and a route for
# 224.0.0.0/4; prints why and returns 1 if it can't.
netns_create() {
  if [ "$(id -u)" -ne 0 ]; then echo "netns: making a network namespace needs root" >&2; return 1; fi
  command -v ip >/dev/null || { echo "netns: ip not found (apt-get install iproute2)" >&2; return 1; }
  ip netns add "$1" || return 1
  if ! { ip -n "$1" link set lo up multicast on && ip -n "$1" route add 224.0.0.0/4 dev lo; }; then
    ip netns delete "$1" 2>/dev/null
    return 1
  fi
}

netns_delete() { ip netns delete "$1" 2>/dev/null; }
