#!/usr/bin/env bash
# Runs docker-compose on docker/compose.yaml (or the file of -f) against
# whichever engine is here: a Docker engine when one answers, else podman
# through its Docker-compatible API. For podman it starts
# `podman system service` on a socket of its own for the length of this
# command and stops it afterwards; containers outlive the service, so
# `up -d` followed by `down` in another call works.
#
# Why docker-compose over podman's socket and not podman-compose: Debian's
# podman-compose (1.0.3) refuses network_mode: host ("cannot set multiple
# networks without bridge network mode"), and the host network is what lets
# DDS discover on loopback.
#
#   docker/compose.sh up --exit-code-from world      (world, monitor, robots)
#   docker/compose.sh -f docker/compose.multihost.yaml --profile robots up
#   docker/compose.sh down
# Everything after the script's name goes to docker-compose; with no -f, the
# project directory is docker/ and the file docker/compose.yaml.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
case "${1:-}" in
  --help|-h)
    sed -n '2,18p' "$0" | sed 's/^# \{0,1\}//'
    exit 0 ;;
esac
command -v docker-compose >/dev/null || { echo "compose: docker-compose missing (apt-get install docker-compose)" >&2; exit 1; }

args=("$@")
# Paths the user names are relative to where they run this, not to the
# compose file's folder (compose's rule for relative paths).
for v in SWARM_OUT SWARM_EXPERIMENT SWARM_DDS_CONFIG SWARM_SECURITY; do
  if [ -n "${!v:-}" ] && [ "${!v#/}" = "${!v}" ]; then export "$v=$PWD/${!v}"; fi
done
# DDS Security: the host's folder is mounted at /etc/swarm/security.
if [ -n "${SWARM_SECURITY:-}" ]; then
  [ -f "$SWARM_SECURITY/ca.pem" ] || { echo "compose: SWARM_SECURITY=$SWARM_SECURITY holds no ca.pem (launch/make_security.sh)" >&2; exit 2; }
  export SWARM_SECURE=/etc/swarm/security
fi
# The run folder must exist before a bind mount names it (else the engine
# makes it, owned by root) and be writable by the programs' user.
out="${SWARM_OUT:-$here/../runs/compose}"
case " $* " in
  *" up "*|*" run "*)
    if [ ! -d "$out" ]; then
      mkdir -p "$out"
      [ "$(id -u)" -eq 0 ] && chown "${SWARM_USER:-1000:1000}" "$out"
      echo "compose: made the run folder $out" >&2
    fi ;;
esac
has_file=0
for a in "${args[@]}"; do
  case "$a" in -f|--file|--file=*) has_file=1 ;; esac
done
[ $has_file -eq 1 ] || args=(-f "$here/compose.yaml" "${args[@]}")
# A run of its own for the one-host swarm, as the launcher gives (the
# multi-host file wants one name on every host: SWARM_RUN, set by the user).
case " $* " in
  *" up "*|*" run "*)
    if [ $has_file -eq 0 ] && [ -z "${SWARM_RUN:-}" ]; then
      SWARM_RUN="run-$(od -An -N4 -tx4 /dev/urandom | tr -d ' ')"
      export SWARM_RUN
      echo "compose: run $SWARM_RUN" >&2
    fi ;;
esac

if command -v docker >/dev/null && timeout 10 docker info >/dev/null 2>&1; then
  exec docker-compose "${args[@]}"
fi
command -v podman >/dev/null || { echo "compose: neither a Docker engine nor podman found" >&2; exit 1; }
export CONTAINERS_CONF="${CONTAINERS_CONF:-$here/containers.conf}"

dir="$(mktemp -d /tmp/swarm-podman-api.XXXXXX)"
sock="$dir/podman.sock"
podman system service --time=0 "unix://$sock" >"$dir/service.log" 2>&1 &
service=$!
stop_service() {
  kill -TERM "$service" 2>/dev/null
  wait "$service" 2>/dev/null
  rm -rf "$dir"
}
trap stop_service EXIT
# Ready when the API answers (bounded: 20 s).
ready=0
for _ in $(seq 200); do
  if [ -S "$sock" ] && curl -sf --unix-socket "$sock" http://podman/_ping >/dev/null 2>&1; then
    ready=1; break
  fi
  kill -0 "$service" 2>/dev/null || break
  sleep 0.1
done
if [ $ready -eq 0 ]; then
  echo "compose: podman's API did not come up on $sock" >&2
  cat "$dir/service.log" >&2
  exit 1
fi
# docker-compose runs in the background so that Ctrl-C (or a TERM to this
# script) reaches it as a TERM, on which `up` stops the containers
# gracefully, while the API it needs is still there; only then does the
# EXIT trap stop the service. (A background command's stdin is /dev/null:
# interactive `run` and `exec` need a Docker engine or podman itself.)
DOCKER_HOST="unix://$sock" docker-compose "${args[@]}" &
child=$!
trap 'kill -TERM "$child" 2>/dev/null' INT TERM
while :; do
  rc=0
  wait "$child" || rc=$?
  # wait returns early when a trap ran; the child may still be stopping.
  kill -0 "$child" 2>/dev/null || break
done
exit "$rc"
