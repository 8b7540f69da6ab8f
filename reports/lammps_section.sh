#!/usr/bin/env bash
# LAMMPS beside psm on Table 1's five distributions (docs/solver-contract.md): runs the study of
# reports/studies_lammps.yaml through psm_verify, prints the Markdown section on stdout (a table
# and a speed-against-error figure). Without lmp on PATH it prints why the section is empty.
# Called by make_report.sh:   lammps_section.sh RESULTS REPORT COMMIT
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
results=$1 report=$2 commit=$3
verify=${PSM_BUILD_DIR:-$root/build}/verification/psm_verify
s=$results/studies-lammps
echo "## LAMMPS beside psm on Table 1's distributions"
echo
if ! command -v lmp > /dev/null; then
  echo "Not run: \`lmp\` is not on PATH (scripts/setup.sh installs the Debian package lammps)."
  exit 0
fi
echo "report: the LAMMPS study (reports/studies_lammps.yaml)" >&2
"$verify" study "$root/reports/studies_lammps.yaml" --out "$s" --runs "$s/runs" --reuse \
  --jobs "$(nproc)" > "$s.log" 2>&1 || { tail -20 "$s.log" >&2; echo "make_report: the LAMMPS study failed" >&2; exit 1; }
cp "$s/table1-lammps.csv" "$report/study-table1-lammps.csv"
cat <<MD
Case \`five-distributions\` at h = 5 and 2.5 mm: psm with the calibrations exact, \`dem\` (normal
and tangential springs) and \`dem-normal\` (normal springs only), and LAMMPS holding the
\`dem-normal\` network as harmonic bonds, minimised to static equilibrium (adapters/lammps,
docs/solver-contract.md). Relative errors of E₂ and ν₂ against Eq. 17; the LAMMPS − psm columns
are LAMMPS against psm's dem-normal, relative (psm_verify's table of the study's derived
quantities). CSV: [study-table1-lammps.csv](study-table1-lammps.csv).

$(cat "$s/table1-lammps.table.md")
MD
gnuplot -e "in='$report/study-table1-lammps.csv'; out='$report/fig-speed-vs-error-lammps'; commit='$commit'" \
  "$root/reports/fig_speed_error_lammps.gp" 2>> "$report/gnuplot.log"
cat <<MD

![speed against error, LAMMPS](fig-speed-vs-error-lammps.png)

Figure: wall time of each run against its larger modulus error, psm by calibration and LAMMPS
(five distributions, h = 5 and 2.5 mm, one run each on the machine that made the report; commit
$commit; [SVG](fig-speed-vs-error-lammps.svg), CSV
[study-table1-lammps.csv](study-table1-lammps.csv)). LAMMPS and psm's \`dem-normal\` hold the
same network and agree to the strain (geometric nonlinearity, ≤ 2e-5); both carry the error of a
normal-spring network, which the exact calibration does not make.
MD
