#!/usr/bin/env bash
# The hard cases of the report (docs/cases.md): the mesh-refinement study (dog-bone peak against h,
# particle-spring and FEM, G_ft = 0 and 10 J/m^2) and the table of every hard-case check, run by
# the harness. Prints the Markdown section on stdout. Called by make_report.sh:
#   hard_section.sh RESULTS REPORT COMMIT
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
results=$1 report=$2 commit=$3
bin=${PSM_BUILD_DIR:-$root/build}
gp() { gnuplot -e "$1" "$root/reports/$2" 2>> "$report/gnuplot.log"; }

echo "report: hard-refinement (study hard-refinement: 5 spacings x G_ft = 0, 10 x psm, psm_fem)" >&2
s=$results/studies
studies=${PSM_STUDIES:-$root/reports/studies.yaml}
rm -f "$s"/hard-refinement.*
rc=0
"$bin/verification/psm_verify" study "$studies" --label report --select hard-refinement --out "$s" \
  --runs "$s/runs" --reuse --jobs "$(nproc)" > "$s-hard.log" 2>&1 || rc=$?
if [[ $rc -ne 0 && $rc -ne 1 ]]; then tail -20 "$s-hard.log" >&2; echo "hard_section: the study failed (exit $rc)" >&2; exit 1; fi
cp "$s/hard-refinement.csv" "$report/study-hard-refinement.csv"
cp "$s/hard-refinement.table.csv" "$report/refinement.csv"
gp "in='$report/refinement.csv'; out='$report/fig-refinement'; logx=1; xl='particle spacing h [m]'; yl='peak force on the top edge [kN/m]'; tl='hard-refinement: dog-bone peak against h (packed D4, exact calibration, particle-stress criterion, psm explicit 2.5 mm/s; FEM Rankine SLA on the same meshes); commit $commit'" fig_lines.gp

echo "report: hard-case checks (psm_verify run --select hard.)" >&2
v=$results/verify-hard
"$bin/verification/psm_verify" run --select hard. --label quick --out "$v" > "$v.log" 2>&1 || true
[[ -f $v/checks.md ]] || { tail -5 "$v.log" >&2; echo "hard_section: no check table" >&2; exit 1; }
cp "$v/checks.csv" "$report/hard-checks.csv"

cat <<MD

## Hard cases (docs/cases.md: numerical stability)

Each hard case is a case file under \`cases/\` with its expected answer derived in the header,
and each check a declared requirement in \`verification/checks.yaml\`; this table is the output
of \`psm_verify run --select hard. --label quick\` at commit \`$commit\`: $(cat "$v/checks.tally.md").
CSV: [hard-checks.csv](hard-checks.csv). Measured values per run: run name (solver and
overrides; the case is the check's), quantity, value and bound.

$(cat "$v/checks.md")

**Mesh refinement** (case \`hard-refinement\`, study \`hard-refinement\`): the dog-bone's peak
[kN/m] against h [m]; every run: [study-hard-refinement.csv](study-hard-refinement.csv).

$(cat "$s/hard-refinement.table.md")

![peak against h](fig-refinement.png)

Figure: peak force against the particle spacing (case hard-refinement, packed D4, exact
calibration, particle-stress criterion, local damping 0.7, 2.5 mm/s; FEM Rankine by sequentially
linear analysis on the same meshes; commit $commit; [SVG](fig-refinement.svg), CSV
[refinement.csv](refinement.csv)). **The study was designed** to show a peak that depends on h
with G_f = 0 and converges with G_f > 0 (docs/cases.md, hard cases). **We find** both FEM series converging (the fillets are smooth, so even
the brittle one-tooth model sees a finite stress concentration), the particle-spring series with
G_ft = 0 converging too (the table's last halving), and the particle-spring series with
G_ft > 0 not governed by G at all: the paper's Eq. 30 breaks a pair in tension only once
σ₁ε₁d/2 > G_ft, i.e. at σ₁ ≈ √(2 G_ft E'/d) (28 MPa at d = 1 mm), long after Eq. 31 (shear, G_fc
= 0) has broken it at 2c/tan(45° + φ/2) = 3.46 MPa; no spring breaks in tension and the peak sits
just below the Mohr–Coulomb cap of 86.6 kN at every h. A fracture energy in Eq. 30 is therefore
not a regularisation: it delays tensile failure by an amount that grows as h^(-1/2).

Speed against error for the failure load: the section on the failure studies in the quasi-static
limit (study \`failure-speed-error\`), where the error is measured against the rate-free peak of
the same particles, not against each series' own finest run.
MD
