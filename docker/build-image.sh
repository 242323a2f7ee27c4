#!/usr/bin/env bash
# Builds the swarm's container image (docker/Dockerfile) with docker when a
# Docker engine answers, else with podman (settings from docker/containers.conf
# through CONTAINERS_CONF, so the machine's /etc stays as it is).
#
# Idempotent: the image carries a hash of the sources it was built from
# (label swarm.source-hash); when the image with that hash exists, nothing is
# built. When the engine has no base image and cannot pull one (no registry
# reachable), the Debian 12 base is made from Debian's own packages:
# debootstrap --variant=minbase bookworm from the mirror apt uses, imported
# as debian:12. Prints every step it takes.
set -euo pipefail

usage() {
  cat <<'USAGE'
usage: docker/build-image.sh [options]

  --tag NAME      image to build (default evolving-swarm:latest, or $SWARM_IMAGE)
  --base NAME     base image of both stages (default debian:12)
  --engine E      docker or podman (default: docker if its engine answers, else podman)
  --force         build even when an image of the same sources exists
  --no-cache      build every layer afresh (implies --force)
  --print-engine  print the engine that would be used and exit
  --help          this text

Exit status: 0 the image is there (built or already up to date), 1 it could
not be built, 2 bad arguments. Needs root for debootstrap when it has to make
the base.
USAGE
}

here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
tag="${SWARM_IMAGE:-evolving-swarm:latest}"
base="debian:12"
engine=""
force=0
no_cache=()
print_engine=0
while [ $# -gt 0 ]; do
  case "$1" in
    --tag) tag="$2"; shift 2 ;;
    --base) base="$2"; shift 2 ;;
    --engine) engine="$2"; shift 2 ;;
    --force) force=1; shift ;;
    --no-cache) force=1; no_cache=(--no-cache); shift ;;
    --print-engine) print_engine=1; shift ;;
    --help|-h) usage; exit 0 ;;
    *) echo "build-image: unknown option $1 (see --help)" >&2; exit 2 ;;
  esac
done

say() { echo "build-image: $*" >&2; }

if [ -z "$engine" ]; then
  # A docker client without a daemon (common) is no engine: ask it.
  if command -v docker >/dev/null && timeout 10 docker info >/dev/null 2>&1; then
    engine=docker
  elif command -v podman >/dev/null; then
    engine=podman
  else
    say "neither a Docker engine nor podman found (apt-get install podman runc)"
    exit 1
  fi
fi
case "$engine" in
  docker) ;;
  podman) export CONTAINERS_CONF="${CONTAINERS_CONF:-$here/containers.conf}" ;;
  *) say "--engine takes docker or podman"; exit 2 ;;
esac
if [ $print_engine -eq 1 ]; then echo "$engine"; exit 0; fi

# What the image is built from: the files the Dockerfile copies, and itself.
sources=(CMakeLists.txt idl util core world_server robot_node monitor experiment launch report sweep inspect dds apps docker/Dockerfile docker/cyclonedds-peers.xml)
source_hash() {
  (cd "$root" && find "${sources[@]}" -type f -print0 | LC_ALL=C sort -z |
     xargs -0 sha256sum | sha256sum | cut -c1-16)
}
hash="$(source_hash)"
if [ $force -eq 0 ] && [ "$($engine image inspect --format '{{ index .Config.Labels "swarm.source-hash" }}' "$tag" 2>/dev/null)" = "$hash" ]; then
  say "$tag is up to date (sources $hash), nothing to build"
  exit 0
fi

# The Debian mirror apt uses here, from one-line or deb822 sources.
apt_mirror() {
  local m=""
  m=$(grep -hs '^deb ' /etc/apt/sources.list /etc/apt/sources.list.d/*.list |
        grep -v security | awk '{for (i = 2; i <= NF; i++) if ($i ~ /^https?:/) { print $i; exit }}' | head -1)
  if [ -z "$m" ]; then
    m=$(grep -hs '^URIs:' /etc/apt/sources.list.d/*.sources | grep -v security | awk '{print $2}' | head -1)
  fi
  echo "${m:-http://deb.debian.org/debian}"
}

make_debian_base() {
  if [ "$(id -u)" -ne 0 ]; then say "making the base needs root (debootstrap)"; return 1; fi
  command -v debootstrap >/dev/null || { say "debootstrap missing (apt-get install debootstrap)"; return 1; }
  local mirror dir
  mirror="$(apt_mirror)"
  dir="$(mktemp -d /tmp/swarm-debian-base.XXXXXX)"
  # shellcheck disable=SC2064  # the directory is fixed now
  trap "rm -rf '$dir'" EXIT
  say "making $base: debootstrap --variant=minbase bookworm $dir $mirror (a few minutes)"
  debootstrap --variant=minbase bookworm "$dir" "$mirror" >"$dir.log" 2>&1 ||
    { say "debootstrap failed, see $dir.log"; return 1; }
  rm -f "$dir.log"
  # apt's caches are not part of a base image.
  rm -rf "$dir"/var/cache/apt/archives/*.deb "$dir"/var/lib/apt/lists/*
  say "importing $dir as $base"
  tar -C "$dir" -c . | $engine import - "$base" >/dev/null
  rm -rf "$dir"
  trap - EXIT
}

if $engine image inspect "$base" >/dev/null 2>&1; then
  say "base $base is there"
else
  say "no $base image; trying to pull it"
  if timeout 60 $engine pull "docker.io/library/$base" >/dev/null 2>&1; then
    [ "$engine" = podman ] && $engine tag "docker.io/library/$base" "$base"
    say "pulled $base"
  elif [ "$base" = debian:12 ]; then
    say "cannot pull $base"
    make_debian_base
  else
    say "cannot pull $base, and only debian:12 can be made here"
    exit 1
  fi
fi

revision="$(git -C "$root" rev-parse --short HEAD 2>/dev/null || echo unknown)"
if [ -n "$(git -C "$root" status --porcelain -- "${sources[@]}" 2>/dev/null)" ]; then
  revision="$revision-dirty"
fi
pull=(--pull=never)
[ "$engine" = docker ] && pull=()   # docker's default pulls only what it lacks
say "building $tag with $engine from $base (sources $hash, revision $revision)"
start=$(date +%s)
$engine build "${pull[@]}" "${no_cache[@]}" -f "$here/Dockerfile" -t "$tag" \
  --build-arg "BASE=$base" --build-arg "GIT_REVISION=$revision" \
  --label "swarm.source-hash=$hash" "$root"
say "built $tag in $(( $(date +%s) - start )) s"
