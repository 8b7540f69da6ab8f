#!/usr/bin/env bash
# The failure studies of the report at the cases' loading rates (paper §3.3 pulling, §3.4
# compression): runs the studies dogbone-failure and ucs-failure of reports/studies.yaml through
# psm_verify (the tables, facts, curves and exported files are its output), plots them and prints
# the Markdown section on stdout. No number is computed here. Called by make_report.sh:
#   failure_section.sh RESULTS REPORT COMMIT
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
results=$1 report=$2 commit=$3
source "$root/reports/report_lib.sh"

echo "report: dogbone-failure, ucs-failure (reports/studies.yaml)" >&2
rm -f "$s"/dogbone-failure.* "$s"/ucs-failure.*
rc=0
"$verify" study "$studies" --label report --select dogbone-failure,ucs-failure --out "$s" --runs "$s/runs" \
  --reuse --jobs "$(nproc)" > "$s-failure.log" 2>&1 || rc=$?
if [[ $rc -ne 0 && $rc -ne 1 ]]; then tail -20 "$s-failure.log" >&2; echo "make_report: the failure studies failed (exit $rc)" >&2; exit 1; fi

# Per exported run (a line of the study): its failure pattern and a particle field; the Markdown
# row of their images. $1 study, $2 particle column, $3 its title.
figures() {
  local id=$1 col=$2 what=$3 head="" sep="" pat="" fld="" f line
  for f in "$s/$id".*.broken_springs.csv; do
    [[ -f $f ]] || continue
    line=${f#"$s/$id."}; line=${line%.broken_springs.csv}
    cp "$f" "$report/$id.$line.broken_springs.csv"
    cp "$s/$id.$line.particles.csv" "$report/$id.$line.particles.csv"
    gp "in='$report/$id.$line.broken_springs.csv'; out='$report/fig-$id-pattern-$line'; tl='$id, $line: broken springs at the end; commit $commit'" fig_failure_pattern.gp
    gp "in='$report/$id.$line.particles.csv'; col='$col'; out='$report/fig-$id-$col-$line'; tl='$id, $line: $what at the end; commit $commit'" fig_particle_field.gp
    head="$head| $line "; sep="$sep|---"
    pat="$pat| ![](fig-$id-pattern-$line.png) "; fld="$fld| ![](fig-$id-$col-$line.png) "
  done
  printf '%s|\n%s|\n%s|\n%s|\n' "$head" "$sep" "$pat" "$fld"
}

cp "$s/dogbone-failure.csv" "$report/study-dogbone-failure.csv"
cp "$s/dogbone-failure.curves.dat" "$report/dogbone-failure.curves.dat"
gp "in='$report/dogbone-failure.curves.dat'; xs=1e6; ys=1e-3; xl='top displacement [um]'; yl='force on the top edge [kN/m]'; tl='dogbone-tension (paper 3.3, Fig. 14/16): force-displacement, particle-spring (exact calibration, 2.5 mm/s, local damping) and FEM Rankine; commit $commit'; out='$report/fig-dogbone-curves'" fig_curves.gp
dogbone_figures=$(figures dogbone-failure damage "particle damage")

cp "$s/ucs-failure.csv" "$report/study-ucs-failure.csv"
cp "$s/ucs-failure.psi.table.csv" "$report/ucs_peaks.csv"
cp "$s/ucs-failure.facts.csv" "$report/ucs-failure.facts.csv"
cp "$s/ucs-failure.curves.dat" "$report/ucs-failure.curves.dat"
gp "in='$report/ucs-failure.curves.dat'; xs=1e4; ys=1.0/0.05/1e6; xl='strain delta/H [1e-3]'; yl='stress F/W [MPa]'; tl='ucs-compression (paper 3.4, Fig. 18): stress-strain, particle-spring (D3 mesh h = 1.4 mm, 20 mm/s) and FEM; commit $commit'; out='$report/fig-ucs-curves'" fig_curves.gp
gp "in='$report/ucs_peaks.csv'; facts='$report/ucs-failure.facts.csv'; out='$report/fig-ucs-peak-psi'; tl='ucs-compression (paper 3.4, Fig. 19): peak stress against psi; commit $commit'" fig_peak_psi.gp
ucs_figures=$(figures ucs-failure equivalent_shear_strain "equivalent shear strain (Eq. 36)")

cat <<MD

## Pulling test — dog-bone (paper §3.3, Fig. 14–16)

$(cat "$s/dogbone-failure.title.txt"). Study \`dogbone-failure\` of reports/studies.yaml (case
\`dogbone-tension\`: 150 mm, gauge 25 × 50 mm, arcs R = 25 mm; rock-38 with σt = c = 3 MPa,
φ = ψ = 30°, G = 0). CSV: [study-dogbone-failure.csv](study-dogbone-failure.csv), curves
[dogbone-failure.curves.dat](dogbone-failure.curves.dat). Runs that failed: $(cat "$s/dogbone-failure.failed.md")

$(cat "$s/dogbone-failure.table.md")

![dog-bone curves](fig-dogbone-curves.png)

Figure: force on the top edge against its displacement ([SVG](fig-dogbone-curves.svg)).

$dogbone_figures

Failure patterns (paper Fig. 15): broken springs at the end of each run (red: tension, blue:
shear; CSV \`dogbone-failure.*.broken_springs.csv\`) and the particle damage (share of broken
bonds; CSV \`dogbone-failure.*.particles.csv\`; the FEM's cracked cells are the \`failed\` field
of its run's mesh.vtu in the run store).
**The paper** finds variants 1, 2, 5 matching the FEM in the elastic part and variant 3 too soft;
variant 1 about 12 % off the FEM peak, variant 2 greatly overestimating it, variant 5 much
closer. **We find** the table above at the case's loading rate; the explicit peaks still carry
the dynamic excess of that rate (the section "Dog-bone: speed against error of the failure
load" below measures it per rate against the rate-free peak), the elastic stiffness does not.
The same variants without a loading rate (event-driven) are in the next section, "The failure
studies in the quasi-static limit", which is where the paper's findings are judged.

## Compression test — UCS (paper §3.4, Fig. 18–20)

$(cat "$s/ucs-failure.title.txt"). Study \`ucs-failure\` (case \`ucs-compression\`: 50 × 100 mm,
c = 3 MPa, φ = 30°, σt = 1 MPa, G = 0). CSV: [study-ucs-failure.csv](study-ucs-failure.csv),
[ucs_peaks.csv](ucs_peaks.csv), curves [ucs-failure.curves.dat](ucs-failure.curves.dat). Runs
that failed: $(cat "$s/ucs-failure.failed.md")

$(cat "$s/ucs-failure.peaks.table.md")

$(cat "$s/ucs-failure.facts.md")

![UCS curves](fig-ucs-curves.png)

![UCS peak against psi](fig-ucs-peak-psi.png)

$ucs_figures

Figures: broken springs and the equivalent shear strain per particle (Eq. 36, paper Fig. 20;
CSV \`ucs-failure.*.particles.csv\`), stress-strain curves ([SVG](fig-ucs-curves.svg)) and peak
against ψ ([SVG](fig-ucs-peak-psi.svg)). **The paper** finds the FEM peak at 10.39 MPa and
ψ ≈ 17° giving it. **We find** the FEM's peak and the particle-spring peaks of the facts above:
at this loading rate the particle-spring peaks lie above the analytical one and rise with ψ;
without a loading rate (event-driven, next section) the peak is 2c·tan(45° + φ/2) for every ψ
and ψ acts on the residual strength only.
MD
