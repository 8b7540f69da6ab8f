#!/usr/bin/env bash
# Benchmark (not a test): time to the converged UCS answer (issue 11, part 4). Case
# ucs-compression at h = 2 mm, psi = 20 deg (mesh D3, exact calibration, particle-stress
# criterion, cst-average, G = 0), through the drop to 80 % of the peak, psm on THREADS threads;
# each setting REPS times: the peak against the Mohr-Coulomb strength 2 c tan(45 + phi/2) =
# 10.3923 MPa (the rate-free peak at every h), the wall time of the whole `psm run` (mesh,
# static start, explicit steps, outputs), median and range; with the machine and its load.
#   bash solver/bench/bench_ucs_time.sh [REPS] [THREADS] [FROM_REST]
#   (defaults: 5, 2, 0; FROM_REST=1 adds the servo run from rest, about 75 s each)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
psm=${PSM_BUILD_DIR:-$root/build}/solver/psm
reps=${1:-5}
threads=${2:-2}
from_rest=${3:-0}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
case_file=$root/cases/ucs-compression.yaml
strength=10.392304845e6


source "$root/solver/bench/bench_lib.sh"
header bench_ucs_time "$reps"
echo "# psm on $threads thread(s)"
echo "| setting | peak [MPa] | vs 10.3923 MPa | steps | wall [s] |"
echo "|---|---|---|---|---|"
common=(--set sweeps=[] --set particles.spacing=0.002 --set material.sliding_friction_angle=20
        --set loading.stop_after_drop=0.8 --set solver.threads="$threads")
settings=("servo 3e-3, elastic start 0.9|loading.rate_control=servo loading.elastic_start=0.9"
          "fixed 20 mm/s, elastic start 0.9|loading.elastic_start=0.9")
[[ $from_rest == 1 ]] && settings+=("servo 3e-3 from rest|loading.rate_control=servo")
for entry in "${settings[@]}"; do
  name=${entry%%|*}
  sets=()
  for s in ${entry#*|}; do sets+=(--set "$s"); done
  for r in $(seq "$reps"); do
    start=$(date +%s.%N)
    "$psm" run "$case_file" "${common[@]}" "${sets[@]}" --out "$tmp/run-$r" > /dev/null 2>&1
    end=$(date +%s.%N)
    awk -v a="$start" -v b="$end" 'BEGIN{print b-a}' > "$tmp/wall-$r"
    [[ $(key "$tmp/run-$r" stopped_after_drop) == true ]] || { echo "run $r did not reach the drop" >&2; exit 1; }
  done
  peak=$(key "$tmp/run-1" peak_stress)
  wall=$(cat "$tmp"/wall-* | stats %.3g)
  printf "| %s | %.4f | %+.3f %% | %s | %s |\n" "$name" "$(awk -v p="$peak" 'BEGIN{print p/1e6}')" \
    "$(awk -v p="$peak" -v q="$strength" 'BEGIN{print 100*(p/q-1)}')" "$(key "$tmp/run-1" explicit_steps)" "$wall"
  rm -f "$tmp"/wall-*
done
echo "# load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
