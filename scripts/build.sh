#!/usr/bin/env bash
# Configures and builds psmbench (Release) into build/ (or $PSM_BUILD_DIR). Extra arguments go
# to cmake's configure step, e.g. scripts/build.sh -DPSM_SANITIZE=ON.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${PSM_BUILD_DIR:-$root/build}
# Paths relative to the checkout in the compiler cache: a fresh clone elsewhere hits the cache.
export CCACHE_BASEDIR="$root"
# BUILD_TESTING on unless an argument says otherwise (a build folder configured before the option
# existed may hold CGAL's OFF in its cache).
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=ON "$@" > "$build.configure.log" 2>&1 ||
  { cat "$build.configure.log"; exit 1; }
cmake --build "$build" -j"$(nproc)"
