#!/usr/bin/env bash
# Installs what is missing, builds with warnings as errors, runs every test
# (the compose tests build the container image first: minutes, once).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/install-container-deps.sh
bash scripts/build.sh -DSWARM_WERROR=ON
cd build
ctest --output-on-failure -j "$(nproc)" --timeout 600
