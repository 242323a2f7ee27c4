# Shared by the compose tests. Usage: source lib.sh SRC DOMAIN
# Skips (exit 77) when this machine has no container engine or no
# docker-compose; sets COMPOSE (docker/compose.sh), WORK (a fresh folder),
# PROJECT (a compose project name of this test alone) and DOMAIN.
set -u
SRC="$1"; DOMAIN="$2"
COMPOSE="$SRC/docker/compose.sh"
fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "SKIP: $*" >&2; exit 77; }
command -v docker-compose >/dev/null || skip "docker-compose not installed (scripts/install-container-deps.sh)"
if ! { command -v docker >/dev/null && timeout 10 docker info >/dev/null 2>&1; }; then
  command -v podman >/dev/null || skip "neither a Docker engine nor podman"
  # Rootless podman (its own image store, uidmap, slirp4netns) is not set up
  # by this project; as root, podman needs nothing beyond its packages.
  [ "$(id -u)" -eq 0 ] || skip "podman without root"
  export CONTAINERS_CONF="$SRC/docker/containers.conf"
  ENGINE=podman
else
  ENGINE=docker
fi
WORK="$(mktemp -d /tmp/swarm-compose.XXXXXX)"
PROJECT="swarmtest$$"
# The containers run as the image's user (uid 1000): the run folder must be
# theirs to write.
if [ "$(id -u)" -eq 0 ]; then
  export SWARM_USER=1000:1000
else
  export SWARM_USER="$(id -u):$(id -g)"
fi
export SWARM_DOMAIN="$DOMAIN"

# The compose projects a test makes; each is brought down and checked.
PROJECTS=("$PROJECT")
# Nothing of a project may remain: containers, pods, networks, volumes.
leftovers() {
  local p label
  for p in "${PROJECTS[@]}"; do
    label="label=com.docker.compose.project=$p"
    $ENGINE ps -a -q --filter "$label"
    $ENGINE volume ls -q --filter "$label"
    $ENGINE network ls -q --filter "$label" 2>/dev/null
    [ "$ENGINE" = podman ] && podman pod ps -q --filter "name=$p"
  done
  true
}
# down_project P [compose options]: brings project P down.
down_project() {
  local p="$1"; shift
  "$COMPOSE" "$@" -p "$p" down --volumes --remove-orphans --timeout 5 >>"$WORK/down.log" 2>&1
}
cleanup() {
  local rc=$?
  down_project "$PROJECT"
  # A test with other projects or compose files brings those down too.
  if declare -F extra_down >/dev/null; then extra_down; fi
  local left
  left="$(leftovers)"
  if [ -n "$left" ]; then
    echo "FAIL: left behind after down: $left" >&2
    cat "$WORK/down.log" >&2
    rc=1
  fi
  rm -rf "$WORK"
  exit $rc
}
trap cleanup EXIT
# The image, built or found up to date (docker/build-image.sh prints which).
build_image() {
  "$SRC/docker/build-image.sh" || fail "docker/build-image.sh failed"
}
