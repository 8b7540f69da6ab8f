#!/usr/bin/env bash
# Writes the method-comparison report: runs the elastic studies (particle-spring) and the failure
# studies (particle-spring and FEM), then tables (Markdown + CSV) and gnuplot figures (PNG + SVG)
# into REPORT_DIR/index.md. PSM_REPORT_ELASTIC_ONLY=1 leaves the failure studies and hard cases
# out; PSM_REPORT_FULL=1 adds the acceptance checks at the paper's sizes (label full).
#   bash reports/make_report.sh [RESULTS_DIR] [REPORT_DIR]      (defaults: results, results/report)
# Needs a build (scripts/build.sh). Every figure names the case, calibration, distribution,
# spacing, solver and commit that produced it.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
results=${1:-$root/results}
report=${2:-$results/report}
commit=$(git -C "$root" rev-parse --short=12 HEAD 2>/dev/null || echo unknown)
git -C "$root" diff --quiet 2>/dev/null || commit="$commit+dirty"
mkdir -p "$results" "$report"

verify=${PSM_BUILD_DIR:-$root/build}/verification/psm_verify
studies=${PSM_STUDIES:-$root/reports/studies.yaml}  # a smaller file with the same study ids: a quick look
s=$results/studies
mkdir -p "$s"
: > "$report/gnuplot.log"
gp() { gnuplot -e "$1" "$root/reports/$2" 2>> "$report/gnuplot.log"; }

# The elastic sections: the studies table1 and elastic-block (reports/studies.yaml), their tables,
# facts and exported fields written by psm_verify (verification/src/study_tables.cpp).
echo "report: the elastic studies (table1, elastic-block)" >&2
rm -f "$s"/table1.* "$s"/elastic-block.*
rc=0
"$verify" study "$studies" --label report --select table1,elastic-block --out "$s" --runs "$s/runs" \
  --reuse --jobs "$(nproc)" > "$s-elastic.log" 2>&1 || rc=$?
if [[ $rc -ne 0 ]]; then tail -20 "$s-elastic.log" >&2; echo "make_report: the elastic studies failed (exit $rc)" >&2; exit 1; fi
cp "$s/table1.csv" "$report/study-table1.csv"
cp "$s/table1.table.csv" "$report/table1.csv"
cp "$s/elastic-block.csv" "$report/study-elastic-block.csv"
for f in "$s"/elastic-block.*.field.csv; do cp "$f" "$report/$(basename "$f")"; done
for cal in exact paper; do
  gp "in='$report/elastic-block.$cal.field.csv'; out='$report/fig-elastic-block-$cal'; cal='$cal'; commit='$commit'" fig_elastic_block.gp
done
gp "in='$report/study-table1.csv'; out='$report/fig-table1-paper'; commit='$commit'" fig_table1.gp

{
  cat <<MD
# psmbench report

Produced by \`bash reports/make_report.sh\` (part of \`bash scripts/main.sh\`) at commit
\`$commit\`, $(date -u +%Y-%m-%d). Solvers: particle-spring (\`psm\`) and the deal.II FEM
reference (\`psm_fem\`); material rock-38 (E = 38 GPa, ν = 0.23, plane strain). The elastic
studies use the static solve and no failure criterion; the failure studies the explicit
quasi-static driver (particle-spring) and incremental Newton or sequentially linear analysis
(FEM). Hard cases: the last section (their checks run by the harness); all acceptance checks:
\`psm_verify run\` (verification/README.md).

## Table 1 — apparent moduli of five particle distributions (paper §3.2)

Case \`five-distributions\` (10 cm × 20 cm, 1 MPa compression), distributions D1–D5, spacings
h = 5, 2.5, 1.25 mm, seed 1, calibrations exact / paper (Eq. 15/16) / paper-fit8. Exact values
E₂ = 40.1225 GPa, ν₂ = 0.29870. Study \`table1\` of reports/studies.yaml (a column pair per
solver and calibration: another solver is one more run block). CSV: [table1.csv](table1.csv),
every run: [study-table1.csv](study-table1.csv).

Relative errors (E2,sim − E2)/E2 and (ν2,sim − ν2)/ν2:

$(cat "$s/table1.table.md")

**The paper** reports errors below 4 % for its worst distribution (its Fig. 12 and Table 1 are
lost). **We find** (from the runs above):

$(cat "$s/table1.facts.md")

The paper calibration's largest errors are on the alternating-diagonal grid (right triangles),
and do not decrease with h (the table's grid rows).

![Table 1, paper calibration](fig-table1-paper.png)

Figure: relative errors of E₂ and ν₂ with the paper calibration against h, per distribution
(case five-distributions, static solve, commit $commit; [SVG](fig-table1-paper.svg)).

The explicit solver against the static solve: the last fact above.

## Elastic block — particle-spring against the CST FEM on the same mesh (paper §3.1, Fig. 10)

Case \`elastic-block\` (18 cm × 17.32 cm, hex lattice h = 2 cm, 115 particles, 190 triangles,
bottom fixed, 1 MPa compression on top). Study \`elastic-block\`: CSV
[study-elastic-block.csv](study-elastic-block.csv), fields \`elastic-block.*.field.csv\`.
Columns: max abs(Δu_x) / max abs(u_x) and RMS(Δu_x) / max abs(u_x), Δu_x the particle-spring
displacement less the CST FEM's on the same mesh.

$(cat "$s/elastic-block.table.md")

![elastic block, paper calibration](fig-elastic-block-paper.png)

Figure: u_x of the particle-spring model with the paper calibration, of the CST FEM, and their
difference (case elastic-block, h = 2 cm, static solve, commit $commit;
[SVG](fig-elastic-block-paper.svg); the exact calibration:
[PNG](fig-elastic-block-exact.png)). **The paper** shows "agreeable" contours (Fig. 10). **We
find** the differences of the table above: the exact calibration equal to the CST to
round-off, the paper calibration's difference confined to the 30-60-90 half triangles at the
sides (the figure).
MD
  bash "$root/reports/speed_error_section.sh" "$results" "$report" "$commit"
  bash "$root/reports/lammps_section.sh" "$results" "$report" "$commit"  # docs/solver-contract.md
  if [[ "${PSM_REPORT_ELASTIC_ONLY:-0}" != 1 ]]; then
    bash "$root/reports/failure_section.sh" "$results" "$report" "$commit"
    bash "$root/reports/quasi_static_section.sh" "$results" "$report" "$commit"
    bash "$root/reports/hard_section.sh" "$results" "$report" "$commit"
  fi
  if [[ "${PSM_REPORT_FULL:-0}" == 1 ]]; then
    bash "$root/reports/full_section.sh" "$results" "$report" "$commit"
  fi
} > "$report/index.md.tmp"
mv "$report/index.md.tmp" "$report/index.md"
echo "report: $report/index.md" >&2
