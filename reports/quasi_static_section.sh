#!/usr/bin/env bash
# The failure studies in the quasi-static limit (docs/failure.md): runs the studies declared in
# reports/studies.yaml through psm_verify (in parallel, in a run store, one tidy CSV per study;
# the tables, facts and figure data are psm_verify's), plots them and prints the Markdown
# section on stdout. No number is computed here. Called by make_report.sh:
#   quasi_static_section.sh RESULTS REPORT COMMIT
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
results=$1 report=$2 commit=$3
source "$root/reports/report_lib.sh"

echo "report: the quasi-static studies (reports/studies.yaml)" >&2
# Exit 1: some runs failed (their rows say so, and the section lists them); 2: bad input.
rc=0
rm -f "$s"/dogbone-chain.* "$s"/ucs-psi.* "$s"/dogbone-variants.* "$s"/failure-speed-error.*
"$verify" study "$studies" --label report --select dogbone-chain,ucs-psi,dogbone-variants,failure-speed-error \
  --out "$s" --runs "$s/runs" --reuse --jobs "$(nproc)" > "$s.log" 2>&1 || rc=$?
if [[ $rc -ne 0 && $rc -ne 1 ]]; then tail -20 "$s.log" >&2; echo "make_report: the studies failed (exit $rc)" >&2; exit 1; fi
for id in dogbone-chain ucs-psi dogbone-variants; do cp "$s/$id.csv" "$report/study-$id.csv"; done
failed_runs=""  # psm_verify's list of each study's failed runs ("none" where none failed)
for id in dogbone-chain ucs-psi dogbone-variants failure-speed-error; do
  [[ "$(< "$s/$id.failed.md")" == none ]] || failed_runs+="$(< "$s/$id.failed.md")"$'\n'
done
[[ -n "$failed_runs" ]] || failed_runs="none"

# The chain per h (psm_verify's tables: a row per spacing, a column per link) and its figure.
cp "$s/dogbone-chain.chain.table.csv" "$report/dogbone_chain.csv"
cp "$s/dogbone-chain.figure.table.csv" "$report/dogbone_chain_figure.csv"
gp "in='$report/dogbone_chain_figure.csv'; out='$report/fig-dogbone-chain'; logx=1; xl='particle spacing h [m] (packed, seed 1)'; yl='peak force on the top edge [kN/m]'; tl='dogbone-tension: the chain FEM -> first break -> rate-free peaks (event-driven, three stress measures) -> explicit peak (2.5 mm/s), exact calibration, particle-stress criterion, G = 0; commit $commit'" fig_lines.gp
# UCS against psi at two spacings, and the figure of the ductility.
cp "$s/ucs-psi.psi.table.csv" "$report/ucs_psi_rate_free.csv"
cp "$s/ucs-psi.ductility.table.csv" "$report/ucs_psi_ductility.csv"
gp "in='$report/ucs_psi_ductility.csv'; out='$report/fig-ucs-psi-rate-free'; xl='sliding friction angle psi [deg]'; yl='displacement at the end / displacement at the peak (per h [m])'; tl='ucs-compression, event-driven (rate-free): how far past the peak the specimen carries load, against psi; D3 mesh, particle-stress criterion, cst-average, exact calibration; commit $commit'" fig_lines.gp
# Speed against error for the failure load (issue 11 part 6): psm_verify's tables, gnuplot's figure.
speed_error_md="(the study failure-speed-error was not run)"
if [[ -f "$s/failure-speed-error.md" ]]; then
  cp "$s/failure-speed-error.csv" "$report/study-failure-speed-error.csv"
  cp "$s/failure-speed-error.lines.dat" "$report/failure-speed-error.lines.dat"
  gp "in='$report/failure-speed-error.lines.dat'; out='$report/fig-failure-speed-error'; floor=1e-4; xl='wall time of the run [s]'; yl='|peak / rate-free peak - 1| (the reference drawn at 1e-4)'; tl=\"$(echo "$(cat "$s/failure-speed-error.title.txt"); commit $commit" | gp_title)\"" fig_speed_lines.gp
  speed_error_md=$(cat "$s/failure-speed-error.md")
fi

cat <<MD

## The failure studies in the quasi-static limit

The studies of this section are declared in \`reports/studies.yaml\` and run by
\`psm_verify study\` (docs/harness.md, "Studies"); their tidy CSVs:
[study-dogbone-chain.csv](study-dogbone-chain.csv), [study-ucs-psi.csv](study-ucs-psi.csv),
[study-dogbone-variants.csv](study-dogbone-variants.csv). The particle-spring rate-free peaks
come from the event-driven driver (\`solver.method: event-driven\`, docs/failure.md): one
spring pair at a time reaches its criterion, the system is re-solved with a sparse Cholesky
update, and the load factor is the one at which the next pair fails — no loading rate, no
damping, no inertia. Material rock-38 (σt = c = 3 MPa, φ = ψ = 30°, G = 0), exact calibration.
Runs of these studies that failed (they are left out of the tables and figures):

$failed_runs

### Dog-bone: from the FEM to the explicit run, per spacing

Case \`dogbone-tension\`, packed particles (D4, seed 1), particle-stress criterion (Eq. 28–32);
the FEM is the Rankine sequentially linear analysis on the same triangles. CSV
[dogbone_chain.csv](dogbone_chain.csv).

$(cat "$s/dogbone-chain.chain.table.md")

$(cat "$s/dogbone-chain.facts.md")

![the chain against h](fig-dogbone-chain.png)

Figure: peak force against h, one line per link of the chain (case dogbone-tension, exact
calibration, particle-stress criterion, packed, psm event-driven and explicit, psm_fem SLA;
commit $commit; [SVG](fig-dogbone-chain.svg)). With the \`element\` stress measure (the
triangle's own CST stress) the particle-spring rate-free peak is the FEM's Rankine peak on the
same mesh where the second fact above holds: the two codes are the same model there. The
particle-averaged measures (\`cst-average\`, \`intact-average\`: Eq. 28 averages the stress
over a particle's triangles) smooth the stress at the notch-free fillet and so break later; the
gap to the FEM shrinks under refinement (its observed order: the first fact above). The explicit run's excess over the rate-free peak is the
dynamic overshoot of its loading rate (issue tracker: rate control).

### Dog-bone: speed against error of the failure load

The explicit driver's peak against the rate-free (event-driven) peak of the same particles, a
line per driver setting over h; the event-driven runs are the reference (error 0, drawn at
1e-4), the FEM's Rankine peak is measured against the same reference (a different model:
its distance is the criterion's, not a rate's). Wall time of the whole run, one run each.
Study \`failure-speed-error\` (CSV [study-failure-speed-error.csv](study-failure-speed-error.csv)).

![failure load: speed against error](fig-failure-speed-error.png)

Figure: wall time against the peak's relative distance to the rate-free peak at the same h
(case dogbone-tension, packed D4, exact calibration, particle-stress criterion, cst-average,
psm explicit at fixed rates and servo, psm event-driven, psm_fem Rankine SLA; commit $commit;
[SVG](fig-failure-speed-error.svg)).

$speed_error_md

### UCS: the rate-free peak, and what ψ changes after it

Case \`ucs-compression\`, D3 mesh, frictionless platens, particle-stress criterion, event-driven
until the end of loading (strain 5e-4) or a collapse. CSV
[ucs_psi_rate_free.csv](ucs_psi_rate_free.csv).

$(cat "$s/ucs-psi.psi.table.md")

$(cat "$s/ucs-psi.facts.md")

![UCS rate-free against psi](fig-ucs-psi-rate-free.png)

Figure: how far past the peak the specimen carries load (displacement at the last event over
the displacement at the peak) against ψ at two spacings (case ucs-compression, exact
calibration, cst-average, D3 mesh, event-driven; commit $commit;
[SVG](fig-ucs-psi-rate-free.svg)). Under the uniform stress of the UCS every spring pair
reaches the Mohr–Coulomb limit of Eq. 31 at the same load, so the rate-free peak is
2c·tan(45° + φ/2) = 10.392 MPa for every ψ (the largest deviation: the first fact above); ψ
acts only after the first break, on the sliding pairs (how the runs ended: the second). A collapse is the
physical end with frictionless platens: once a band runs through the specimen steeper than ψ
(docs/failure.md) the upper block slides off with no load, so the strength left at the end is
zero; what ψ changes is how far past the peak the specimen carries load first (ψ = 10° → 30°:
the third fact above, per spacing).

### The paper's findings, restated

Event-driven runs of the paper's dog-bone variants at its size (h = 0.9 mm packed, 1.15 mm
mesh), each beside the FEM Rankine peak on its own particles. CSV
[study-dogbone-variants.csv](study-dogbone-variants.csv).

$(cat "$s/dogbone-variants.table.md")

The paper's findings for the pulling test (Fig. 14/16), in the quasi-static limit:

$(cat "$s/dogbone-variants.facts.md")

The paper's Fig. 19 (the UCS peak rises with ψ, ψ ≈ 17° matching the FEM) does not hold in the
quasi-static limit: the rate-free peak changes from ψ = 10° to 30° by the last facts of the UCS
list above (per spacing); the rise the paper and our explicit runs at 20 mm/s show is the dynamic excess of
the loading rate, which the friction of the sliding pairs modulates.
MD
