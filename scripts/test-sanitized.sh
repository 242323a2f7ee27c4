#!/usr/bin/env bash
# The unit and multi-process tests built with AddressSanitizer and
# UndefinedBehaviorSanitizer (SWARM_SANITIZE, build-asan/): any finding ends
# its program with a report and the test fails, and so does a leak at exit.
# The compose tests are left out: their image holds a Release build.
# About 10 minutes to build and 6 to test on 2 cores.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSWARM_SANITIZE=address,undefined \
  -DSWARM_BUILD_BENCH=OFF -DSWARM_WERROR=ON >/dev/null
cmake --build build-asan -j "$(nproc)" >&2
cd build-asan
# Leaks of third-party caches meant to last the process (fontconfig's) are
# suppressed by name in tests/sanitizers/lsan.supp; any other leak fails.
export ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  LSAN_OPTIONS="suppressions=$PWD/../tests/sanitizers/lsan.supp print_suppressions=0"
ctest --output-on-failure -j "$(nproc)" -E '^Compose\.' --timeout 900
