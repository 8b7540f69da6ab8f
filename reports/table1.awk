# Table 1 (paper §3.2) from a five-distributions sweep table.csv: relative errors of E2 and nu2
# per distribution and spacing (rows) and calibration (columns), static solves only.
BEGIN { FS = "," }
NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
{
  if ($col["method"] != "static" || $col["status"] != "ok") next
  key = $col["distribution"] " | " $col["spacing"]
  if (!(key in seen)) { seen[key] = 1; rows[++n_rows] = key }
  cal = $col["calibration"]
  if (!(cal in cal_seen)) { cal_seen[cal] = 1; cals[++n_cals] = cal }
  e2[key, cal] = $col["E2_error"]; nu2[key, cal] = $col["nu2_error"]
  np[key] = $col["n_particles"]
}
END {
  printf "Table 1 (particle-spring, static solve, plane strain, rock-38): |E2,sim - E2|/E2 and |nu2,sim - nu2|/nu2\n\n"
  printf "| distribution | h [m] | particles |"
  for (c = 1; c <= n_cals; ++c) printf " %s E2 err | %s nu2 err |", cals[c], cals[c]
  printf "\n|---|---|---|"
  for (c = 1; c <= n_cals; ++c) printf "---|---|"
  printf "\n"
  for (r = 1; r <= n_rows; ++r) {
    printf "| %s | %s |", rows[r], np[rows[r]]
    for (c = 1; c <= n_cals; ++c) printf " %.2e | %.2e |", e2[rows[r], cals[c]], nu2[rows[r], cals[c]]
    printf "\n"
  }
}
