#!/usr/bin/env bash
# The README's test command: installs what is missing, builds, runs the whole test suite
# (including the real-transport integration tests, which start and stop their own servers).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
jobs=$(nproc 2>/dev/null || echo 2)
ctest --test-dir build --output-on-failure -j"$jobs" "$@"
