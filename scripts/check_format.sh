#!/usr/bin/env bash
# Every C++ source and header shall be formatted by the committed .clang-format (CTest
# `format.clang-format`, in the default run). Version 14 (Debian 12's clang-format): another
# version formats some constructs differently. Prints the files that differ, exit 1.
# Usage: scripts/check_format.sh [--fix]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
cf=$(command -v clang-format-14 || command -v clang-format || true)
if [[ -z $cf ]] || ! "$cf" --version | grep -q 'version 14\.'; then
  echo "check_format: clang-format 14 not found (scripts/setup.sh installs it)" >&2
  exit 1
fi
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.h' '*.cpp')
else
  mapfile -t files < <(find . -path './build*' -prune -o \( -name '*.h' -o -name '*.cpp' \) -print)
fi
if [[ ${1:-} == --fix ]]; then
  "$cf" -i "${files[@]}"
  exit 0
fi
# One run over every file; each difference is reported as "file:line:col: error: ...".
if ! out=$("$cf" --dry-run -Werror "${files[@]}" 2>&1); then
  echo "not formatted by .clang-format (scripts/check_format.sh --fix):"
  grep -oE '^[^:]+:[0-9]+:[0-9]+: error' <<< "$out" | cut -d: -f1 | sort -u | sed 's/^/  /'
  exit 1
fi
echo "check_format: ${#files[@]} files formatted"
