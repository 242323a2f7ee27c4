#!/usr/bin/env bash
# Installs the Debian packages the compose tests (tests/compose/) and
# docker/ use: podman with runc (crun, podman's default, fails on hosts with
# cgroups in hybrid mode), debootstrap (makes the Debian 12 base image when
# no registry serves one), docker-compose (driven over podman's Docker API:
# Debian's podman-compose refuses network_mode: host), curl (asks that API
# whether it is up). Does nothing when they are all present; works as root
# or through sudo. scripts/test.sh calls it; scripts/run.sh does not need it.
set -euo pipefail

exec bash "$(dirname "$0")/install-deps.sh" podman runc debootstrap docker-compose curl
