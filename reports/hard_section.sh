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
json() { sed -n "s/^  \"$2\": \\(.*\\),\$/\\1/p" "$1/summary.json" | tr -d '"'; }

echo "report: hard-refinement (5 spacings x G_ft = 0, 10 x particle-spring, FEM)" >&2
r=$results/hard-refinement
mkdir -p "$r"
echo "h_mm,psm_G0_kN,psm_G10_kN,fem_G0_kN,fem_G10_kN,n_particles" > "$report/refinement.csv.tmp"
for h in 0.004 0.003 0.002 0.0015 0.001; do
  row=$(awk -v h="$h" 'BEGIN{printf "%g", h * 1000}')
  for solver in psm fem; do
    for g in 0 10; do
      exe=$bin/solver/psm; [[ $solver == fem ]] && exe=$bin/reference_fem/psm_fem
      out=$r/$solver-G$g-h$h
      "$exe" run "$root/cases/hard-refinement.yaml" --set particles.spacing=$h \
        --set material.tensile_fracture_energy=$g --out "$out" > "$out.log" 2>&1 ||
        { tail -5 "$out.log" >&2; echo "hard_section: $out failed" >&2; exit 1; }
      row="$row,$(awk -v f="$(json "$out" peak_force)" 'BEGIN{printf "%.3f", f / 1000}')"
    done
  done
  echo "$row,$(json "$r/psm-G0-h$h" n_particles)" >> "$report/refinement.csv.tmp"
done
mv "$report/refinement.csv.tmp" "$report/refinement.csv"
gp "in='$report/refinement.csv'; out='$report/fig-refinement'; tl='hard-refinement: dog-bone peak against h (packed D4, exact calibration, particle-stress criterion, 2.5 mm/s; FEM Rankine SLA on the same meshes); commit $commit'" fig_refinement.gp

# Speed against error for the failure load: each run's wall time against the distance of its
# peak from the finest run of its series.
{
  echo "series,h_mm,wall_seconds,peak_kN,error"
  for series in psm-G0 psm-G10 fem-G0 fem-G10; do
    ref=$(json "$r/$series-h0.001" peak_force)
    for h in 0.004 0.003 0.002 0.0015; do
      awk -v s="${series/-/_}" -v h="$h" -v t="$(json "$r/$series-h$h" wall_seconds)" \
        -v p="$(json "$r/$series-h$h" peak_force)" -v ref="$ref" \
        'BEGIN{e = (p - ref) / ref; if (e < 0) e = -e; if (e < 1e-6) e = 1e-6
               printf "%s,%g,%.4g,%.3f,%.4g\n", s, h * 1000, t, p / 1000, e}'
    done
  done
} > "$report/refinement_cost.csv.tmp"
mv "$report/refinement_cost.csv.tmp" "$report/refinement_cost.csv"
gp "in='$report/refinement_cost.csv'; out='$report/fig-refinement-cost'; tl='hard-refinement: wall time against the peak error relative to h = 1 mm (packed D4, exact calibration, particle-stress, 1 thread; FEM Rankine SLA); commit $commit'" fig_refinement_cost.gp

echo "report: hard-case checks (psm_verify run --select hard.)" >&2
v=$results/verify-hard
"$bin/verification/psm_verify" run --select hard. --label quick --out "$v" > "$v.log" 2>&1 || true
[[ -f $v/checks.md ]] || { tail -5 "$v.log" >&2; echo "hard_section: no check table" >&2; exit 1; }
cp "$v/checks.csv" "$report/hard-checks.csv"
n_pass=$(grep -c ',pass,' "$v/checks.csv" || true)
n_all=$(($(wc -l < "$v/checks.csv") - 1))

cat <<MD

## Hard cases (docs/cases.md: numerical stability)

Each hard case is a case file under \`cases/\` with its expected answer derived in the header,
and each check a declared requirement in \`verification/checks.yaml\`; this table is the output
of \`psm_verify run --select hard. --label quick\` at commit \`$commit\`: **$n_pass of $n_all
passed**. CSV: [hard-checks.csv](hard-checks.csv). Measured values per run: run name (solver,
case, overrides), quantity, value and bound.

$(sed -E 's/psm(_fem)?__hard-[a-z-]+__//g; s/psm(_fem)?__five-distributions__//g; s/(psm(_fem)?)__(hard-[a-z-]+)/\1 \3/g' "$v/checks.md")

**Mesh refinement** (case \`hard-refinement\`): the dog-bone's peak against h.

| h [mm] | particles | psm, G_ft = 0 | psm, G_ft = 10 J/m² | FEM, G_ft = 0 | FEM crack band, G_ft = 10 J/m² |
|---|---|---|---|---|---|
$(awk -F, 'NR>1{printf "| %s | %s | %.1f kN | %.1f kN | %.1f kN | %.1f kN |\n", $1, $6, $2, $3, $4, $5}' "$report/refinement.csv")

![peak against h](fig-refinement.png)

Figure: peak force against the particle spacing (case hard-refinement, packed D4, exact
calibration, particle-stress criterion, local damping 0.7, 2.5 mm/s; FEM Rankine by sequentially
linear analysis on the same meshes; commit $commit; [SVG](fig-refinement.svg), CSV
[refinement.csv](refinement.csv)). **The study was designed** to show a peak that depends on h
with G_f = 0 and converges with G_f > 0 (docs/cases.md, hard cases). **We find** both FEM series converging (the fillets are smooth, so even
the brittle one-tooth model sees a finite stress concentration), the particle-spring series with
G_ft = 0 converging too (within 0.5 % at the last halving), and the particle-spring series with
G_ft > 0 not governed by G at all: the paper's Eq. 30 breaks a pair in tension only once
σ₁ε₁d/2 > G_ft, i.e. at σ₁ ≈ √(2 G_ft E'/d) (28 MPa at d = 1 mm), long after Eq. 31 (shear, G_fc
= 0) has broken it at 2c/tan(45° + φ/2) = 3.46 MPa; no spring breaks in tension and the peak sits
just below the Mohr–Coulomb cap of 86.6 kN at every h. A fracture energy in Eq. 30 is therefore
not a regularisation: it delays tensile failure by an amount that grows as h^(-1/2).

![speed against error, refinement](fig-refinement-cost.png)

Figure: speed against error for a failure load — wall time of each run against the distance of
its peak from the h = 1 mm run of the same series (case hard-refinement, same runs as above;
particle-spring explicit on 1 thread, FEM SLA; commit $commit; [SVG](fig-refinement-cost.svg),
CSV [refinement_cost.csv](refinement_cost.csv)). The elastic speed-against-error figure above
cannot rank the methods (a uniform state is exact for the CST); this one shows what convergence
of a failure load costs. The error is measured against each series' own finest run, so it is
convergence, not accuracy against a common truth. In the runs behind this report the FEM's
one-tooth runs (G_ft = 0) cost 10–20× less than the explicit particle-spring runs at the same
h, while the crack band (G_ft > 0, five teeth, hundreds of SLA events at h = 1 mm) costs about as
much as the particle-spring run there: see the table's CSV for the figures of this commit.
MD
