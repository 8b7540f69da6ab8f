#!/usr/bin/env bash
# Fuzzes the case loader for a bounded time (default 300 s) with libFuzzer (clang), seeded with
# the catalogue's case files; crashes are written to build-fuzz/crashes/. Not part of the tests.
#   bash scripts/fuzz.sh [SECONDS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-300}
build=$root/build-fuzz
command -v clang++ > /dev/null || { echo "fuzz: needs clang++ (apt-get install clang libclang-rt-14-dev)" >&2; exit 1; }
CXX=clang++ cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPSM_FUZZ=ON -DPSM_BUILD_FEM=OFF \
  -DPSM_BUILD_BENCHMARKS=OFF > "$build.configure.log" 2>&1 || { cat "$build.configure.log"; exit 1; }
cmake --build "$build" --target fuzz_case_loader -j"$(nproc)"
mkdir -p "$build/corpus" "$build/crashes"
cp "$root"/cases/*.yaml "$build/corpus/"
"$build/verification/fuzz_case_loader" "$build/corpus" -max_total_time="$seconds" \
  -artifact_prefix="$build/crashes/" -max_len=8192 -timeout=10 2>&1 | tail -15
