#!/usr/bin/env bash
# The test command: set-up, build, then the unit tests and quick checks under CTest.
# Longer checks carry the label `full` and are left out here (run: ctest --test-dir build -L full).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/setup.sh
bash scripts/build.sh "$@"
ctest --test-dir "${PSM_BUILD_DIR:-$root/build}" --output-on-failure --no-tests=error -j"$(nproc)" -LE full
