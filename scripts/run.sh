#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job on its embedded
# default. Extra arguments go to the main job (try --help).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
exec ./build/world_server/world_demo "$@"
