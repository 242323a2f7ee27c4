#!/usr/bin/env bash
# Installs the Debian packages this project builds and tests with, or the
# packages named as arguments (scripts/install-container-deps.sh).
# Does nothing when they are all present; works as root or through sudo.
set -euo pipefail

PACKAGES=(
  cmake g++ make
  cyclonedds-dev cyclonedds-tools
  libeigen3-dev
  libprotobuf-dev protobuf-compiler
  libspdlog-dev
  libgtest-dev libgmock-dev
  libbenchmark-dev
  libzstd-dev pkgconf
  nlohmann-json3-dev
  gnuplot-nox
  iproute2
  # swarm_inspect: gossip --png, and the capture recipe's test (docs/inspect.md)
  graphviz tcpdump tshark
  # swarm_view: cairo draws, ffmpeg encodes, a font for the captions;
  # civetweb serves the page; chromium runs its test (tests/view/browser,
  # with playwright-core from npm and the machine's Node.js)
  libcairo2-dev ffmpeg fonts-dejavu-core
  libcivetweb-dev chromium
)

if [ $# -gt 0 ]; then PACKAGES=("$@"); fi

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  SUDO="sudo"
fi

echo "$(basename "$0" .sh): installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -q
$SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
