# speed_vs_error.csv from a five-distributions sweep table.csv: one row per run with its wall
# time, the larger of its E2 and nu2 errors, and what produced it.
BEGIN { FS = ","; OFS = "," ; print "wall_seconds,error,distribution,spacing,calibration,method,n_particles" }
NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
$col["status"] == "ok" {
  e = $col["E2_error"] + 0; n = $col["nu2_error"] + 0; if (n > e) e = n
  if (e < 1e-16) e = 1e-16   # round-off floor, so that log axes can show it
  print $col["wall_seconds"], e, $col["distribution"], $col["spacing"], $col["calibration"], $col["method"], $col["n_particles"]
}
