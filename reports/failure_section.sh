#!/usr/bin/env bash
# The failure studies of the report (paper §3.3 pulling, §3.4 compression): runs the
# particle-spring sweeps and the FEM, writes tables, curves and figures, and prints the Markdown
# section on stdout. Called by make_report.sh: failure_section.sh RESULTS REPORT COMMIT
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
results=$1 report=$2 commit=$3
psm=${PSM_BUILD_DIR:-$root/build}/solver/psm
fem=${PSM_BUILD_DIR:-$root/build}/reference_fem/psm_fem
gp() { gnuplot -e "$1" "$root/reports/$2" 2>> "$report/gnuplot.log"; }

echo "report: dogbone-tension (4 particle-spring variants + FEM Rankine)" >&2
"$psm" sweep "$root/cases/dogbone-tension.yaml" --out "$results/dogbone-tension" 2> "$results/dogbone-tension.log" ||
  { tail -5 "$results/dogbone-tension.log" >&2; exit 1; }
"$fem" run "$root/cases/dogbone-tension.yaml" --set fem.failure_model=rankine \
  --out "$results/dogbone-tension/fem-rankine" > "$results/dogbone-tension/fem.log" 2>&1 ||
  { tail -5 "$results/dogbone-tension/fem.log" >&2; exit 1; }
echo "report: ucs-compression (psi = 10..30 deg + FEM Mohr-Coulomb)" >&2
"$psm" sweep "$root/cases/ucs-compression.yaml" --out "$results/ucs-compression" 2> "$results/ucs-compression.log" ||
  { tail -5 "$results/ucs-compression.log" >&2; exit 1; }
"$fem" run "$root/cases/ucs-compression.yaml" --out "$results/ucs-compression/fem" > "$results/ucs-compression/fem.log" 2>&1 ||
  { tail -5 "$results/ucs-compression/fem.log" >&2; exit 1; }

json() { sed -n "s/^  \"$2\": \\(.*\\),\$/\\1/p" "$1/summary.json" | tr -d '"'; }
d=$results/dogbone-tension
fem_peak=$(json "$d/fem-rankine" peak_force)
# The FEM's elastic stiffness: its first curve point (SLA is linear up to the first crack).
fem_k=$(awk -F, 'NR==1 {for (i = 1; i <= NF; ++i) c[$i] = i; next}
  $c["displacement"] != 0 {k = $c["force"] / $c["displacement"]; printf "%.10g", (k < 0 ? -k : k); exit}' "$d/fem-rankine/curve.csv")
cp "$d/table.csv" "$report/dogbone-tension.csv"
files="" titles=""
for v in criterion-particle-stress criterion-conventional calibration-dem_criterion-conventional distribution-mesh_spacing-0.00115; do
  cp "$d/$v/curve.csv" "$report/dogbone-curve-$v.csv"
  files="$files $report/dogbone-curve-$v.csv"; titles="$titles psm:$v"
done
cp "$d/fem-rankine/curve.csv" "$report/dogbone-curve-fem-rankine.csv"
files="$files $report/dogbone-curve-fem-rankine.csv"; titles="$titles FEM:Rankine(SLA)"
gp "files='$files'; titles='$titles'; xcol='displacement'; ycol='force'; xs=1e6; ys=1e-3; xl='top displacement [um]'; yl='force on the top edge [kN/m]'; tl='dogbone-tension (paper 3.3, Fig. 14/16): force-displacement, particle-spring (exact calibration, 2.5 mm/s, local damping) and FEM Rankine; commit $commit'; out='$report/fig-dogbone-curves'" fig_curves.gp

for v in criterion-particle-stress criterion-conventional calibration-dem_criterion-conventional distribution-mesh_spacing-0.00115; do
  cp "$d/$v/broken_springs.csv" "$report/dogbone-broken-$v.csv"
  gp "in='$report/dogbone-broken-$v.csv'; out='$report/fig-dogbone-pattern-$v'; tl='dogbone-tension, $v: broken springs at the end; commit $commit'" fig_failure_pattern.gp
  cp "$d/$v/particles.csv" "$report/dogbone-particles-$v.csv"
  gp "in='$report/dogbone-particles-$v.csv'; col=6; out='$report/fig-dogbone-damage-$v'; tl='dogbone-tension, $v: particle damage at the end; commit $commit'" fig_particle_field.gp
done

u=$results/ucs-compression
cp "$u/table.csv" "$report/ucs-compression.csv"
awk -F, 'NR==1{for(i=1;i<=NF;++i)c[$i]=i;next} $c["status"]=="ok"{v=$c["variant"]; sub(/.*=/,"",v); print v "," $c["peak_stress"]/1e6}' "$u/table.csv" |
  sort -t, -k1,1n | { echo "psi_deg,peak_stress_MPa"; cat; } > "$report/ucs_peaks.csv"
fem_ucs=$(json "$u/fem" peak_stress)
files="" titles=""
for psi in 10 15 20 25 30; do
  cp "$u/sliding_friction_angle-$psi/curve.csv" "$report/ucs-curve-psi$psi.csv"
  files="$files $report/ucs-curve-psi$psi.csv"; titles="$titles psm:psi=$psi"
done
cp "$u/fem/curve.csv" "$report/ucs-curve-fem.csv"
files="$files $report/ucs-curve-fem.csv"; titles="$titles FEM:Mohr-Coulomb"
gp "files='$files'; titles='$titles'; xcol='displacement'; ycol='force'; xs=1e4; ys=1.0/0.05/1e6; xl='strain delta/H [1e-3]'; yl='stress F/W [MPa]'; tl='ucs-compression (paper 3.4, Fig. 18): stress-strain, particle-spring (D3 mesh h = 1.4 mm, 20 mm/s) and FEM; commit $commit'; out='$report/fig-ucs-curves'" fig_curves.gp
for psi in 10 20 30; do
  cp "$u/sliding_friction_angle-$psi/particles.csv" "$report/ucs-particles-psi$psi.csv"
  gp "in='$report/ucs-particles-psi$psi.csv'; col=7; out='$report/fig-ucs-shear-psi$psi'; tl='ucs-compression, psi = $psi deg: equivalent shear strain (Eq. 36) at the end; commit $commit'" fig_particle_field.gp
  cp "$u/sliding_friction_angle-$psi/broken_springs.csv" "$report/ucs-broken-psi$psi.csv"
  gp "in='$report/ucs-broken-psi$psi.csv'; out='$report/fig-ucs-pattern-psi$psi'; tl='ucs-compression, psi = $psi deg: broken springs; commit $commit'" fig_failure_pattern.gp
done
gp "in='$report/ucs_peaks.csv'; fem=$fem_ucs/1e6; out='$report/fig-ucs-peak-psi'; tl='ucs-compression (paper 3.4, Fig. 19): peak stress against psi; commit $commit'" fig_peak_psi.gp
psi_at=$(awk -F, -v t=10.392 'NR>1{if(n && (p-t)*($2-t)<=0 && p!=$2){printf "%.1f", a+(t-p)*($1-a)/($2-p); found=1; exit} a=$1; p=$2; n=1} END{if(!found) printf "none in 10-30"}' "$report/ucs_peaks.csv")

cat <<MD

## Pulling test — dog-bone (paper §3.3, Fig. 14–16)

Case \`dogbone-tension\` (150 mm, gauge 25 × 50 mm, arcs R = 25 mm; rock-38 with σt = c = 3 MPa,
φ = ψ = 30°, G = 0), top pulled at 2.5 mm/s, exact calibration, local damping 0.7, 1 thread.
Variant 4 is the FEM with a Rankine criterion (sequentially linear analysis, same case file).
CSV: [dogbone-tension.csv](dogbone-tension.csv) and \`dogbone-curve-*.csv\`.

| variant | particles | peak [kN/m] | vs FEM | elastic stiffness [GN/m²] | vs FEM | broken springs |
|---|---|---|---|---|---|---|
$(awk -F, -v fp="$fem_peak" -v fk="$fem_k" 'NR==1{for(i=1;i<=NF;++i)c[$i]=i;next} $c["status"]=="ok"{printf "| %s | %s | %.1f | %+.1f %% | %.2f | %+.1f %% | %s |\n", $c["variant"], $c["n_particles"], $c["peak_force"]/1e3, 100*($c["peak_force"]/fp-1), $c["elastic_stiffness"]/1e9, (fk>0?100*($c["elastic_stiffness"]/fk-1):0), $c["broken_springs"]}' "$d/table.csv")
| FEM Rankine (variant 4) | $(json "$d/fem-rankine" n_particles) | $(awk -v f="$fem_peak" 'BEGIN{printf "%.1f", f/1e3}') | — | $(awk -v k="$fem_k" 'BEGIN{printf "%.2f", k/1e9}') | — | — |

![dog-bone curves](fig-dogbone-curves.png)

Figure: force on the top edge against its displacement ([SVG](fig-dogbone-curves.svg)).

| particle-stress, packed | conventional | DEM | particle-stress, FEM-mesh nodes |
|---|---|---|---|
| ![](fig-dogbone-pattern-criterion-particle-stress.png) | ![](fig-dogbone-pattern-criterion-conventional.png) | ![](fig-dogbone-pattern-calibration-dem_criterion-conventional.png) | ![](fig-dogbone-pattern-distribution-mesh_spacing-0.00115.png) |
| ![](fig-dogbone-damage-criterion-particle-stress.png) | ![](fig-dogbone-damage-criterion-conventional.png) | ![](fig-dogbone-damage-calibration-dem_criterion-conventional.png) | ![](fig-dogbone-damage-distribution-mesh_spacing-0.00115.png) |

Failure patterns (paper Fig. 15): broken springs at the end of each run (red: tension, blue:
shear; CSV \`dogbone-broken-*.csv\`) and the particle damage (share of broken bonds; CSV
\`dogbone-particles-*.csv\`; the FEM's cracked cells are the \`failed\` field of
results/dogbone-tension/fem-rankine/mesh.vtu).
**The paper** finds variants 1, 2, 5 matching the FEM in the elastic part and variant 3 too soft;
variant 1 about 12 % off the FEM peak, variant 2 greatly overestimating it, variant 5 much
closer. **We find** the table above at the case's loading rate; the explicit peaks still
carry the dynamic excess of that rate (77.3, 70.9, 67.0, 65.1 kN at 10, 5, 2.5, 1.25 mm/s on the
packed variant, solver/README.md), the elastic stiffness does not. The same variants without a
loading rate (event-driven) are in the next section, "The failure studies in the quasi-static
limit", which is where the paper's findings are judged.

## Compression test — UCS (paper §3.4, Fig. 18–20)

Case \`ucs-compression\` (50 × 100 mm, D3 mesh h = 1.4 mm, frictionless platens, c = 3 MPa,
φ = 30°, σt = 1 MPa, G = 0), platen 20 mm/s, particle-stress criterion, ψ = 10…30°; the FEM with
Mohr–Coulomb (associated, perfect plasticity). CSV: [ucs-compression.csv](ucs-compression.csv),
[ucs_peaks.csv](ucs_peaks.csv), \`ucs-curve-*.csv\`.

| ψ [deg] | peak stress [MPa] |
|---|---|
$(awk -F, 'NR>1{printf "| %s | %.2f |\n", $1, $2}' "$report/ucs_peaks.csv")
| FEM (φ = 30°) | $(awk -v f="$fem_ucs" 'BEGIN{printf "%.3f", f/1e6}') |

ψ at which the particle-spring peak equals 10.392 MPa (linear interpolation): $psi_at.

![UCS curves](fig-ucs-curves.png)

![UCS peak against psi](fig-ucs-peak-psi.png)

| ψ = 10° | ψ = 20° | ψ = 30° |
|---|---|---|
| ![](fig-ucs-pattern-psi10.png) | ![](fig-ucs-pattern-psi20.png) | ![](fig-ucs-pattern-psi30.png) |
| ![](fig-ucs-shear-psi10.png) | ![](fig-ucs-shear-psi20.png) | ![](fig-ucs-shear-psi30.png) |

Figures: broken springs and the equivalent shear strain per particle (Eq. 36, paper Fig. 20;
CSV \`ucs-particles-psi*.csv\`), stress-strain curves
([SVG](fig-ucs-curves.svg)) and peak against ψ
([SVG](fig-ucs-peak-psi.svg)); the equivalent shear strain per particle (Eq. 36) after the peak
is in each run's \`mesh.vtu\` (results/ucs-compression/*/). **The paper** finds the FEM peak at
10.39 MPa and ψ ≈ 17° giving it. **We find** the FEM at the analytical peak and, at this
loading rate, particle-spring peaks above it that rise with ψ; without a loading rate
(event-driven, next section) the peak is 10.392 MPa for every ψ and ψ acts on the residual
strength only.
MD
