#!/usr/bin/env bash
# Installs the Debian packages the compose tests (tests/compose/) and
# docker/ use: podman with runc (crun, podman's default, fails on hosts with
# cgroups in hybrid mode), debootstrap (makes the Debian 12 base image when
# no registry serves one), docker-compose (driven over podman's Docker API:
# Debian's podman-compose refuses network_mode: host), curl (asks that API
# whether it is up). Does nothing when they are all present; works as root
# or through sudo. scripts/test.sh calls it; scripts/run.sh does not need it.
set -euo pipefail

PACKAGES=(podman runc debootstrap docker-compose curl)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi
echo "install-container-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
