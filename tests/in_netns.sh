#!/usr/bin/env bash
# Runs a test in a network namespace of its own (issue 33): its DDS traffic
# then reaches nothing outside it, so two copies of the suite on one
# machine, or a user's swarm on the same domain id, cannot mix with it. The
# namespace (unshare -n) has only a loopback, brought up here, and ends with
# the test's last process: nothing to delete, also when the test fails.
# Without the rights (not root, no unshare or ip), the test runs as it is,
# on the domain id of its own it is given, and says so.
# Usage: in_netns.sh COMMAND...
if [ "${SWARM_IN_NETNS:-}" != 1 ]; then
  if [ "$(id -u)" = 0 ] && command -v unshare >/dev/null && command -v ip >/dev/null && unshare -n true 2>/dev/null; then
    export SWARM_IN_NETNS=1
    exec unshare -n -- bash -c 'ip link set lo up && exec "$@"' in_netns "$@"
  fi
  echo "in_netns: no network namespace here (needs root, unshare and ip): the test shares the machine's network" >&2
fi
exec "$@"
