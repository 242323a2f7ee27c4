#!/usr/bin/env bash
# Configures and builds into build/ (Release). Extra arguments go to cmake's
# configure step, e.g. -DSWARM_WERROR=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build build -j "$(nproc)" >&2  # progress on stderr: stdout is the program's
