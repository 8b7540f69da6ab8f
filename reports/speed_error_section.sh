#!/usr/bin/env bash
# Speed against error on the elastic problems with closed forms (issue 13 part 5): runs the
# studies `speed-error-*` and `norms-floors` of reports/studies.yaml through psm_verify (one tidy CSV per study,
# and from its `lines`: ID.lines.dat for the figure, ID.md with the tables, ID.title.txt), plots
# one figure per problem and prints the Markdown section on stdout. No number is computed here:
# the tables and the sentences are psm_verify's (verification/src/study_lines.cpp). Called by
# make_report.sh:  speed_error_section.sh RESULTS REPORT COMMIT
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
results=$1 report=$2 commit=$3
source "$root/reports/report_lib.sh"
jobs=$(nproc)
load=$(cut -d' ' -f1-3 /proc/loadavg)

echo "report: speed against error (reports/studies.yaml, speed-error-*)" >&2
rm -f "$s"/speed-error-*.md "$s"/speed-error-*.title.txt "$s"/speed-error-*.lines.dat "$s"/norms-floors.*
rc=0
"$verify" study "$studies" --label report --select speed-error-,norms-floors --out "$s" --runs "$s/runs" \
  --reuse --jobs "$jobs" > "$s-speed-error.log" 2>&1 || rc=$?
if [[ $rc -ne 0 && $rc -ne 1 ]]; then tail -20 "$s-speed-error.log" >&2; echo "make_report: the speed-error studies failed (exit $rc)" >&2; exit 1; fi

cat <<MD

## Speed against error on problems with closed forms

Four elastic problems whose exact solution is known, each a study of \`reports/studies.yaml\`
run by \`psm_verify study\`: a line per method over four spacings h, the relative energy norm
of the error (common/norms, docs/verification.md) against the time of the solve itself
(\`solve_seconds\`: not the start-up, the mesh or the files; the whole run is \`wall_seconds\`
in the CSV). Methods: the particle-spring static solve with the exact, paper (Eq. 15/16),
paper-fit8 and DEM calibrations, the damped explicit solver with the exact calibration, and the
FEM with P1 and P2 triangles (deal.II's FE_SimplexP) and P3 triangles (the project's own
Lagrange element: deal.II 9.4 crashes in FE_SimplexP<2>(3)'s constructor; it gives deal.II's P2
solution at degree 2), each with the direct solver (UMFPACK) and CG + AMG (Trilinos ML). Each run was
repeated (the \`repeat\` of the study): times are the median and [range]. Machine: $jobs cores
shared with other work (load average $load when the studies started), $jobs runs at a time,
psm on one thread.
MD

for t in "$s"/speed-error-*.title.txt; do  # the studies just run (the files are removed first)
  [[ -f "$t" ]] || continue
  id=$(basename "$t" .title.txt)
  cp "$s/$id.csv" "$report/study-$id.csv"
  cp "$s/$id.lines.dat" "$report/$id.lines.dat"
  title=$(cat "$t")
  gp "in='$report/$id.lines.dat'; out='$report/fig-$id'; xl='solve time [s] (median of the repetitions; bars: range)'; yl='relative energy norm of the error'; tl=\"$(echo "$title; commit $commit" | gp_title)\"" fig_speed_lines.gp
  cat <<MD

### \`$id\`

$title. CSV: [study-$id.csv](study-$id.csv).

![speed against error, $id](fig-$id.png)

Figure: relative energy error against solve time, a line per method over h (study \`$id\`,
its title above; commit $commit; [SVG](fig-$id.svg)).

$(cat "$s/$id.md")
MD
done

if [[ -f "$s/norms-floors.md" ]]; then
  cp "$s/norms-floors.csv" "$report/study-norms-floors.csv"
  cat <<MD

### The floors of the approximate calibrations, per distribution

$(cat "$s/norms-floors.title.txt"). The runs of the checks \`norms.*\` (verification/checks.yaml:
the exact calibration's rates within 0.1 on every distribution, the floors' bounds). Where the
exact calibration's error halves with h, the paper's, paper-fit8's (off the isosceles
triangles) and the DEM's stay. CSV: [study-norms-floors.csv](study-norms-floors.csv).

$(cat "$s/norms-floors.md")
MD
fi
