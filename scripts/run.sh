#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job on its embedded
# default: the whole 50-robot swarm in one process, self-adaptive tau,
# season 1, 15,000,000 ticks (the paper's run length; a few minutes here).
# Extra arguments go to swarm_run (try --help); Ctrl-C stops, --resume goes on.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
bash scripts/build.sh
exec ./build/bin/swarm_run "$@"
