#!/usr/bin/env bash
# The main job: set-up, build, then the default report (reports/make_report.sh): the paper's
# elastic studies (§3.1, §3.2) with the particle-spring solver, tables and figures under
# results/report/, summarised on the terminal.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
bash scripts/setup.sh
bash scripts/build.sh
results=${PSM_RESULTS:-$root/results}
bash reports/make_report.sh "$results" "$results/report"
echo
cat "$results/report/table1.md"
echo
cat "$results/elastic-block/table.md" | tail -5
echo
echo "Report: $results/report/index.md (figures PNG + SVG, the CSV behind each)"
echo "Per run: $results/<case>/<variant>/ (params.yaml, summary.json, field.csv, mesh.vtu)"
