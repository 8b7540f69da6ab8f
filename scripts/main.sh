#!/usr/bin/env bash
# The main job: set-up, build, then the paper's elastic studies (§3.1, §3.2) with the
# particle-spring solver, written under results/ and summarised on the terminal.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/setup.sh
bash scripts/build.sh
psm=${PSM_BUILD_DIR:-$root/build}/solver/psm
out=${PSM_RESULTS:-$root/results}
mkdir -p "$out"

echo "== five-distributions (paper §3.2, Table 1): 5 distributions x 3 calibrations x 3 spacings"
"$psm" sweep cases/five-distributions.yaml --out "$out/five-distributions" 2> "$out/five-distributions.log" ||
  { tail -20 "$out/five-distributions.log"; exit 1; }
awk -f reports/table1.awk "$out/five-distributions/table.csv" > "$out/five-distributions/table1.md.tmp"
mv "$out/five-distributions/table1.md.tmp" "$out/five-distributions/table1.md"
cat "$out/five-distributions/table1.md"

echo
echo "== elastic-block (paper §3.1, Fig. 10): u_x against the CST FEM on the same 190 triangles"
"$psm" sweep cases/elastic-block.yaml --out "$out/elastic-block" 2> "$out/elastic-block.log" ||
  { tail -20 "$out/elastic-block.log"; exit 1; }
cat "$out/elastic-block/table.md"
echo
echo "Results: $out (per-run params.yaml, summary.json, field.csv, mesh.vtu; table.csv, table.md)"
