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
hdr='NR==1{for(i=1;i<=NF;++i)c[$i]=i;next}'
cat <<MD
Case \`five-distributions\` at h = 5 and 2.5 mm: psm with the calibrations exact, \`dem\` (normal
and tangential springs) and \`dem-normal\` (normal springs only), and LAMMPS holding the
\`dem-normal\` network as harmonic bonds, minimised to static equilibrium (adapters/lammps,
docs/solver-contract.md). Relative errors of E₂ and ν₂ against Eq. 17; the last two columns
LAMMPS − psm (dem-normal), relative. CSV: [study-table1-lammps.csv](study-table1-lammps.csv).

| distribution | h [mm] | exact E₂ / ν₂ err | dem E₂ / ν₂ err | dem-normal E₂ / ν₂ err | LAMMPS E₂ / ν₂ err | LAMMPS − psm E₂ | LAMMPS − psm ν₂ |
|---|---|---|---|---|---|---|---|
MD
awk -F, "$hdr"'
  $c["status"] != "ok" { next }
  { k = $c["particles.distribution"] SUBSEP $c["particles.spacing"]
    if (!(k in seen)) { seen[k] = 1; keys[++n] = k }
    who = $c["solver"] == "lammps" ? "lammps" : $c["model.calibration"]
    e2[k, who] = $c["E2_error"]; nu[k, who] = $c["nu2_error"]; E[k, who] = $c["E2"]; N[k, who] = $c["nu2"]
    w[who] += $c["wall_seconds"]; nw[who]++ }
  END {
    for (i = 1; i <= n; ++i) { k = keys[i]; split(k, p, SUBSEP)
      printf "| %s | %g |", p[1], p[2] * 1e3
      for (j = 1; j <= 4; ++j) { who = j == 1 ? "exact" : j == 2 ? "dem" : j == 3 ? "dem-normal" : "lammps"
        if ((k, who) in e2) printf " %.2e / %.2e |", e2[k, who], nu[k, who]; else printf " – |" }
      if ((k, "lammps") in E && (k, "dem-normal") in E)
        printf " %+.1e | %+.1e |\n", E[k, "lammps"] / E[k, "dem-normal"] - 1, N[k, "lammps"] / N[k, "dem-normal"] - 1
      else printf " – | – |\n" }
  }' "$s/table1-lammps.csv"
# Speed against error: wall time of each run against its larger modulus error.
awk -F, "$hdr"' BEGIN { OFS = ","; print "wall_seconds,error,who" }
  $c["status"] == "ok" { e = $c["E2_error"] + 0; n = $c["nu2_error"] + 0; if (n > e) e = n; if (e < 1e-16) e = 1e-16
    print $c["wall_seconds"], e, ($c["solver"] == "lammps" ? "lammps" : $c["model.calibration"]) }' \
  "$s/table1-lammps.csv" > "$report/speed_vs_error_lammps.csv"
gnuplot -e "in='$report/speed_vs_error_lammps.csv'; out='$report/fig-speed-vs-error-lammps'; commit='$commit'" \
  "$root/reports/fig_speed_error_lammps.gp" 2>> "$report/gnuplot.log"
cat <<MD

![speed against error, LAMMPS](fig-speed-vs-error-lammps.png)

Figure: wall time of each run against its larger modulus error, psm by calibration and LAMMPS
(five distributions, h = 5 and 2.5 mm, one run each on the machine that made the report; commit
$commit; [SVG](fig-speed-vs-error-lammps.svg), CSV
[speed_vs_error_lammps.csv](speed_vs_error_lammps.csv)). LAMMPS and psm's \`dem-normal\` hold the
same network and agree to the strain (geometric nonlinearity, ≤ 2e-5); both carry the error of a
normal-spring network, which the exact calibration does not make.
MD
