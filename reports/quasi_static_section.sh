#!/usr/bin/env bash
# The failure studies in the quasi-static limit (docs/failure.md): runs the studies declared in
# reports/studies.yaml through psm_verify (in parallel, in a run store, one tidy CSV per study),
# then tables and figures from those CSVs, and prints the Markdown section on stdout. Every
# number in the prose is read from the CSVs. Called by make_report.sh:
#   quasi_static_section.sh RESULTS REPORT COMMIT
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
results=$1 report=$2 commit=$3
source "$root/reports/report_lib.sh"

echo "report: the quasi-static studies (reports/studies.yaml)" >&2
# Exit 1: some runs failed (their rows say so, and the section lists them); 2: bad input.
rc=0
rm -f "$s/failure-speed-error.md" "$s/failure-speed-error.lines.dat"
"$verify" study "$studies" --label report --select dogbone-chain,ucs-psi,dogbone-variants,failure-speed-error \
  --out "$s" --runs "$s/runs" --reuse --jobs "$(nproc)" > "$s.log" 2>&1 || rc=$?
if [[ $rc -ne 0 && $rc -ne 1 ]]; then tail -20 "$s.log" >&2; echo "make_report: the studies failed (exit $rc)" >&2; exit 1; fi
failed_runs=$(grep "^study .*: run .* failed" "$s.log" | sed 's/^study \([^:]*\): run \(.*\)/- \1: \2/' || true)
[[ -n "$failed_runs" ]] || failed_runs="none"
for id in dogbone-chain ucs-psi dogbone-variants; do cp "$s/$id.csv" "$report/study-$id.csv"; done

# col NAME: awk snippet that maps header names to columns (c["name"]).
hdr='NR==1{for(i=1;i<=NF;++i)c[$i]=i;next}'

# The chain per h: one row per spacing, one column per link (kN).
awk -F, "$hdr"'
  $c["status"]!="ok" {next}
  { h = $c["particles.spacing"] * 1e3; hs[h] = 1; f = $c["peak_force"] / 1e3 }
  $c["solver"]=="psm_fem" { fem[h] = f; next }
  $c["solver.method"]=="event-driven" { ed[h, $c["model.particle_stress"]] = f
    if ($c["model.particle_stress"]=="cst-average") fb[h] = $c["first_break_force"] / 1e3; next }
  { ex[h] = f }
  END {
    print "h_mm,FEM Rankine (SLA),psm first break (cst-average),psm rate-free cst-average,psm rate-free intact-average,psm rate-free element,psm explicit 2.5 mm/s"
    n = 0; for (h in hs) list[++n] = h + 0
    for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j) if (list[j] > list[i]) { t = list[i]; list[i] = list[j]; list[j] = t }
    for (i = 1; i <= n; ++i) { h = list[i]
      printf "%g,%.3f,%.3f,%.3f,%.3f,%.3f,%.3f\n", h, fem[h], fb[h], ed[h, "cst-average"], ed[h, "intact-average"], ed[h, "element"], ex[h] }
  }' "$s/dogbone-chain.csv" > "$report/dogbone_chain.csv"
gp "in='$report/dogbone_chain.csv'; out='$report/fig-dogbone-chain'; logx=1; xl='particle spacing h [mm] (packed, seed 1)'; yl='peak force on the top edge [kN/m]'; tl='dogbone-tension: the chain FEM -> first break -> rate-free peaks (event-driven, three stress measures) -> explicit peak (2.5 mm/s), exact calibration, particle-stress criterion, G = 0; commit $commit'" fig_lines.gp
chain_table=$(awk -F, 'NR==1{next} {printf "| %s | %.2f | %.2f | %.2f | %.2f | %.2f | %.2f | %+.2f %% | %+.2f %% |\n", $1, $2, $3, $4, $5, $6, $7, 100*($4/$2-1), 100*($7/$4-1)}' "$report/dogbone_chain.csv")
# Observed order of the cst-average gap to the FEM between the coarsest and the finest spacing.
gap_rate=$(awk -F, 'NR==1{next} {h[++n]=$1; g[n]=($4-$2)/$2} END{if (g[1]>0 && g[n]>0) printf "%.2f", log(g[1]/g[n])/log(h[1]/h[n]); else printf "n/a"}' "$report/dogbone_chain.csv")
element_gap=$(awk -F, 'NR==1{next} {d=($6-$2)/$2; if (d<0) d=-d; if (d>m) m=d} END{printf "%.1e", m}' "$report/dogbone_chain.csv")
element_verdict=$(awk -v g="$element_gap" 'BEGIN{print (g + 0 <= 1e-4) ? "is the FEM'"'"'s Rankine peak on the same mesh (largest difference over h: " g "): the two codes are the same model there" : "differs from the FEM'"'"'s Rankine peak on the same mesh by up to " g ""}')

# UCS: the peak, the force left at the end and how far past the peak the specimen carries load,
# against psi, two spacings.
awk -F, "$hdr"'
  { h = $c["particles.spacing"] * 1e3; psi = $c["material.sliding_friction_angle"] + 0
    hs[h] = 1; ps[psi] = 1 }
  $c["status"]!="ok" { pk[h, psi] = rs[h, psi] = dr[h, psi] = ""; next }
  { pk[h, psi] = sprintf("%.4f", $c["peak_stress"] / 1e6)
    rs[h, psi] = sprintf("%.4f", $c["peak_stress"] * $c["final_force_ratio"] / 1e6); dr[h, psi] = sprintf("%.4f", $c["final_displacement_ratio"]) }
  END {
    n = 0; for (h in hs) hl[++n] = h + 0
    for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j) if (hl[j] > hl[i]) { t = hl[i]; hl[i] = hl[j]; hl[j] = t }
    m = 0; for (p in ps) pl[++m] = p + 0
    for (i = 1; i <= m; ++i) for (j = i + 1; j <= m; ++j) if (pl[j] < pl[i]) { t = pl[i]; pl[i] = pl[j]; pl[j] = t }
    printf "psi_deg"; for (i = 1; i <= n; ++i) printf ",peak h = %g mm [MPa],end stress h = %g mm [MPa],last displacement / peak displacement h = %g mm", hl[i], hl[i], hl[i]; print ""
    for (k = 1; k <= m; ++k) { printf "%g", pl[k]; for (i = 1; i <= n; ++i) printf ",%s,%s,%s", pk[hl[i], pl[k]], rs[hl[i], pl[k]], dr[hl[i], pl[k]]; print "" }
  }' "$s/ucs-psi.csv" > "$report/ucs_psi_rate_free.csv"
# The figure: the ductility (last displacement over peak displacement) against psi.
awk -F, 'BEGIN{OFS=","} {printf "%s", $1; for (i = 4; i <= NF; i += 3) printf ",%s", $i; print ""}' "$report/ucs_psi_rate_free.csv" > "$report/ucs_psi_ductility.csv"
gp "in='$report/ucs_psi_ductility.csv'; out='$report/fig-ucs-psi-rate-free'; xl='sliding friction angle psi [deg]'; yl='displacement at the end / displacement at the peak'; tl='ucs-compression, event-driven (rate-free): how far past the peak the specimen carries load, against psi; D3 mesh, particle-stress criterion, cst-average, exact calibration; commit $commit'" fig_lines.gp
ucs_table=$(awk -F, 'NR==1{printf "| ψ [deg] |"; for(i=2;i<=NF;++i) printf " %s |", $i; printf "\n|---|"; for(i=2;i<=NF;++i) printf "---|"; print ""; next} {printf "| %s |", $1; for(i=2;i<=NF;++i) printf ($i == "" ? " failed |" : " %.3f |"), $i; print ""}' "$report/ucs_psi_rate_free.csv")
ucs_peak_spread=$(awk -F, 'NR==1{next} {for(i=2;i<=NF;i+=3){if($i=="")continue; d=($i-10.392304845)/10.392304845; if(d<0)d=-d; if(d>m)m=d}} END{printf "%.1e", m}' "$report/ucs_psi_rate_free.csv")
ucs_stops=$(awk -F, "$hdr"' $c["status"]=="ok" {n[$c["stop_reason"]]++} END {sep=""; for (k in n) {printf "%s%d × %s", sep, n[k], k; sep=", "}}' "$s/ucs-psi.csv")
ucs_ductility_trend=$(awk -F, 'NR==1{for(i=4;i<=NF;i+=3) name[i]=$i; next} {for(i=4;i<=NF;i+=3){ if($i=="") continue; if(first[i]=="") first[i]=$i; last[i]=$i }} END{sep=""; for(i=4;i<=NF;i+=3){n=name[i]; sub(/.*h = /, "h = ", n); printf "%s%s: %.2f → %.2f", sep, n, first[i], last[i]; sep="; "}}' "$report/ucs_psi_rate_free.csv")

# The paper's variants at its size, event-driven, beside the FEM on the same particles.
v=$s/dogbone-variants.csv
variant_rows=$(awk -F, "$hdr"'
  $c["status"]!="ok" {next}
  $c["solver"]=="psm_fem" { fem[$c["particles.distribution"]==""?"packed":$c["particles.distribution"]] = $c["peak_force"]; kf[$c["particles.distribution"]==""?"packed":$c["particles.distribution"]] = $c["elastic_stiffness"]; next }
  { d = $c["particles.distribution"]==""?"packed":$c["particles.distribution"]
    name = ($c["model.calibration"]=="dem") ? "3 DEM, conventional" : ($c["model.criterion"]=="conventional" ? "2 conventional criterion" : (d=="mesh" ? "5 particle-stress, FEM-mesh nodes" : "1 particle-stress"))
    r[++n] = name; dist[n] = d; pk[n] = $c["peak_force"]; fb[n] = $c["first_break_force"]; k[n] = $c["elastic_stiffness"]; np[n] = $c["n_particles"] }
  END { for (i = 1; i <= n; ++i) printf "| %s | %s (%s) | %.2f | %.2f | %.2f | %+.1f %% | %.2f | %+.1f %% |\n", r[i], dist[i], np[i], fb[i]/1e3, pk[i]/1e3, fem[dist[i]]/1e3, 100*(pk[i]/fem[dist[i]]-1), k[i]/1e9, (kf[dist[i]]>0 ? 100*(k[i]/kf[dist[i]]-1) : 0) }' "$v")
# Which of the paper's findings hold in the quasi-static limit: computed, never typed.
findings=$(awk -F, "$hdr"'
  $c["status"]!="ok" {next}
  $c["solver"]=="psm_fem" { d = $c["particles.distribution"]==""?"packed":$c["particles.distribution"]; fem[d] = $c["peak_force"]; next }
  { d = $c["particles.distribution"]==""?"packed":$c["particles.distribution"]
    key = ($c["model.calibration"]=="dem") ? 3 : ($c["model.criterion"]=="conventional" ? 2 : (d=="mesh" ? 5 : 1))
    pk[key] = $c["peak_force"]; k[key] = $c["elastic_stiffness"]; dd[key] = d }
  END {
    e1 = pk[1]/fem["packed"] - 1; e2 = pk[2]/fem["packed"] - 1; e5 = pk[5]/fem["mesh"] - 1; s3 = k[3]/k[1] - 1
    printf "- variant 1 about 12 %% below the FEM: %s (%+.1f %%);\n", (e1 < -0.06 && e1 > -0.18) ? "holds" : "does not hold", 100*e1
    printf "- variant 2 (conventional criterion) greatly above the FEM: %s (%+.1f %%);\n", (e2 > 0.10) ? "holds" : "does not hold", 100*e2
    printf "- variant 3 (DEM) too soft: %s (stiffness %+.1f %% against variant 1);\n", (s3 < -0.01) ? "holds" : "does not hold", 100*s3
    printf "- variant 5 (FEM-mesh nodes) much closer to the FEM than variant 1: %s (%+.1f %% against %+.1f %%).\n", ((e5 < 0 ? -e5 : e5) < (e1 < 0 ? -e1 : e1)) ? "holds" : "does not hold", 100*e5, 100*e1
  }' "$v")
# Speed against error for the failure load (issue 11 part 6): psm_verify's tables, gnuplot's figure.
speed_error_md="(the study failure-speed-error was not run)"
if [[ -f "$s/failure-speed-error.md" ]]; then
  cp "$s/failure-speed-error.csv" "$report/study-failure-speed-error.csv"
  cp "$s/failure-speed-error.lines.dat" "$report/failure-speed-error.lines.dat"
  gp "in='$report/failure-speed-error.lines.dat'; out='$report/fig-failure-speed-error'; floor=1e-4; xl='wall time of the run [s]'; yl='|peak / rate-free peak - 1| (the reference drawn at 1e-4)'; tl=\"$(echo "$(cat "$s/failure-speed-error.title.txt"); commit $commit" | gp_title)\"" fig_speed_lines.gp
  speed_error_md=$(cat "$s/failure-speed-error.md")
fi
psi_trend=$(awk -F, 'NR==1{next} {if(NR==2){a2=$2;a5=$5} b2=$2; b5=$5} END{printf "%+.2e and %+.2e", b2/a2-1, b5/a5-1}' "$report/ucs_psi_rate_free.csv")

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

| h [mm] | FEM [kN/m] | first break | rate-free cst-average | intact-average | element | explicit 2.5 mm/s | cst-average vs FEM | explicit vs rate-free |
|---|---|---|---|---|---|---|---|---|
$chain_table

![the chain against h](fig-dogbone-chain.png)

Figure: peak force against h, one line per link of the chain (case dogbone-tension, exact
calibration, particle-stress criterion, packed, psm event-driven and explicit, psm_fem SLA;
commit $commit; [SVG](fig-dogbone-chain.svg)). With the \`element\` stress measure (the
triangle's own CST stress) the particle-spring rate-free peak $element_verdict. The
particle-averaged measures (\`cst-average\`, \`intact-average\`: Eq. 28 averages the stress
over a particle's triangles) smooth the stress at the notch-free fillet and so break later; the
gap to the FEM shrinks under refinement (observed order of the cst-average gap between the
coarsest and finest h: $gap_rate). The explicit run's excess over the rate-free peak is the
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

$ucs_table

![UCS rate-free against psi](fig-ucs-psi-rate-free.png)

Figure: how far past the peak the specimen carries load (displacement at the last event over
the displacement at the peak) against ψ at two spacings (case ucs-compression, exact
calibration, cst-average, D3 mesh, event-driven; commit $commit;
[SVG](fig-ucs-psi-rate-free.svg)). Under the uniform stress of the UCS every spring pair
reaches the Mohr–Coulomb limit of Eq. 31 at the same load, so the rate-free peak is
2c·tan(45° + φ/2) = 10.392 MPa for every ψ (largest deviation: $ucs_peak_spread); ψ acts only
after the first break, on the sliding pairs. How the runs ended: $ucs_stops. A collapse is the
physical end with frictionless platens: once a band runs through the specimen steeper than ψ
(docs/failure.md) the upper block slides off with no load, so the strength left at the end is
zero; what ψ changes is how far past the peak the specimen carries load first (ψ = 10° → 30°:
$ucs_ductility_trend).

### The paper's findings, restated

Event-driven runs of the paper's dog-bone variants at its size (h = 0.9 mm packed, 1.15 mm
mesh), each beside the FEM Rankine peak on its own particles. CSV
[study-dogbone-variants.csv](study-dogbone-variants.csv).

| variant | particles (n) | first break [kN/m] | rate-free peak [kN/m] | FEM [kN/m] | vs FEM | stiffness [GN/m²] | vs FEM |
|---|---|---|---|---|---|---|---|
$variant_rows

The paper's findings for the pulling test (Fig. 14/16), in the quasi-static limit:

$findings

The paper's Fig. 19 (the UCS peak rises with ψ, ψ ≈ 17° matching the FEM) does not hold in the
quasi-static limit: the rate-free peak changes by $psi_trend (coarse, fine spacing) from ψ =
10° to 30°; the rise the paper and our explicit runs at 20 mm/s show is the dynamic excess of
the loading rate, which the friction of the sliding pairs modulates.
MD
