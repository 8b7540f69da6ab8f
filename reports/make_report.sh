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
psm=${PSM_BUILD_DIR:-$root/build}/solver/psm
commit=$(git -C "$root" rev-parse --short=12 HEAD 2>/dev/null || echo unknown)
git -C "$root" diff --quiet 2>/dev/null || commit="$commit+dirty"
mkdir -p "$results" "$report"

run_sweep() {  # case
  "$psm" sweep "$root/cases/$1.yaml" --out "$results/$1" 2> "$results/$1.log" ||
    { tail -20 "$results/$1.log" >&2; echo "make_report: the $1 sweep failed" >&2; exit 1; }
}
echo "report: five-distributions sweep (50 runs)" >&2
run_sweep five-distributions
echo "report: elastic-block sweep (3 runs)" >&2
run_sweep elastic-block
echo "report: five-distributions on the FEM (15 runs, for speed against error)" >&2
fem=${PSM_BUILD_DIR:-$root/build}/reference_fem/psm_fem
mkdir -p "$results/five-distributions-fem"
for dist in hex grid mesh packed jitter; do
  for h in 0.005 0.0025 0.00125; do
    out=$results/five-distributions-fem/$dist-$h
    "$fem" run "$root/cases/five-distributions.yaml" --set particles.distribution=$dist \
      --set particles.spacing=$h --out "$out" > "$out.log" 2>&1 ||
      { tail -5 "$out.log" >&2; echo "make_report: FEM run $out failed" >&2; exit 1; }
  done
done

# Tables and the CSV behind each figure.
awk -f "$root/reports/table1.awk" "$results/five-distributions/table.csv" > "$report/table1.md"
cp "$results/five-distributions/table.csv" "$report/five-distributions.csv"
awk -f "$root/reports/speed_error.awk" "$results/five-distributions/table.csv" > "$report/speed_vs_error.csv"
for s in "$results"/five-distributions-fem/*/summary.json; do  # the FEM's rows: method fem
  awk -F': ' '{gsub(/[",]/, "", $2); gsub(/[" ]/, "", $1); v[$1] = $2}
    END {e = v["E2_error"] + 0; n = v["nu2_error"] + 0; if (n > e) e = n; if (e < 1e-16) e = 1e-16
         print v["wall_seconds"] "," e "," v["distribution"] "," v["spacing"] ",cst-fem,fem," v["n_particles"]}' "$s"
done >> "$report/speed_vs_error.csv"
cp "$results/elastic-block/table.csv" "$report/elastic-block.csv"
for cal in exact paper paper-fit8; do
  cp "$results/elastic-block/calibration-$cal/field.csv" "$report/elastic-block-field-$cal.csv"
done

# Figures.
: > "$report/gnuplot.log"
gp() { gnuplot -e "$1" "$root/reports/$2" 2>> "$report/gnuplot.log"; }
for cal in exact paper; do
  gp "in='$report/elastic-block-field-$cal.csv'; out='$report/fig-elastic-block-$cal'; cal='$cal'; commit='$commit'" fig_elastic_block.gp
done
gp "in='$report/speed_vs_error.csv'; out='$report/fig-speed-vs-error'; commit='$commit'" fig_speed_error.gp
gp "in='$report/five-distributions.csv'; out='$report/fig-table1-paper'; commit='$commit'" fig_table1.gp

explicit_max=$(awk -F, 'NR==1{for(i=1;i<=NF;++i)c[$i]=i;next} $c["method"]=="explicit"{if($c["explicit_vs_static"]>m)m=$c["explicit_vs_static"]} END{printf "%.1e", m}' "$results/five-distributions/table.csv")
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
E₂ = 40.1225 GPa, ν₂ = 0.29870. CSV: [five-distributions.csv](five-distributions.csv).

$(sed 1,2d "$report/table1.md")

**The paper** reports errors below 4 % for its worst distribution (its Fig. 12 and Table 1 are
lost). **We find** round-off with the exact calibration on every distribution, and with the
paper's calibration errors of 0.1–1.6 % on four distributions but 5.8 % (E₂) and 10.6 % (ν₂) on
the alternating-diagonal grid (right triangles), which do not decrease with h.

![Table 1, paper calibration](fig-table1-paper.png)

Figure: relative errors of E₂ and ν₂ with the paper calibration against h, per distribution
(case five-distributions, static solve, commit $commit; [SVG](fig-table1-paper.svg)).

Explicit against static (h = 5 mm, exact calibration, local damping 0.7): largest
max|u_explicit − u_static| / max|u_static| over the five distributions = $explicit_max.

## Elastic block — particle-spring against the CST FEM on the same mesh (paper §3.1, Fig. 10)

Case \`elastic-block\` (18 cm × 17.32 cm, hex lattice h = 2 cm, 115 particles, 190 triangles,
bottom fixed, 1 MPa compression on top). CSV: [elastic-block.csv](elastic-block.csv), fields
\`elastic-block-field-*.csv\`.

| calibration | max abs(Δu_x) / max abs(u_x) | RMS(Δu_x) / max abs(u_x) |
|---|---|---|
$(awk -F, 'NR==1{for(i=1;i<=NF;++i)c[$i]=i;next}{printf "| %s | %s | %s |\n", $c["calibration"], $c["ux_max_diff_rel"], $c["ux_rms_diff_rel"]}' "$results/elastic-block/table.csv")

![elastic block, paper calibration](fig-elastic-block-paper.png)

Figure: u_x of the particle-spring model with the paper calibration, of the CST FEM, and their
difference (case elastic-block, h = 2 cm, static solve, commit $commit;
[SVG](fig-elastic-block-paper.svg); the exact calibration:
[PNG](fig-elastic-block-exact.png)). **The paper** shows "agreeable" contours (Fig. 10). **We
find** the exact calibration equal to the CST to round-off and the paper calibration within
3.2 % of max |u_x|, the difference confined to the 30-60-90 half triangles at the sides.

## Speed against error

![speed against error](fig-speed-vs-error.png)

Figure: wall time of each five-distributions run against its larger modulus error, by
calibration and solver (all distributions and spacings; commit $commit;
[SVG](fig-speed-vs-error.svg), CSV [speed_vs_error.csv](speed_vs_error.csv)). For a uniform
state the exact calibration is exact at any h, so its error is round-off at every cost; the
paper calibration buys nothing with refinement on the grid.
MD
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
