#!/usr/bin/env bash
# Benchmark (not a test): the event-driven driver against the explicit driver on the dog-bone
# (case dogbone-tension, packed, exact calibration, particle-stress criterion, cst-average,
# G = 0, 1 thread). For each spacing: the event-driven run's time to the peak, its events per
# second and its peak; the explicit runs at each loading rate: peak, its error against the
# rate-free peak, time to the peak. Median and range over REPS repetitions, with the machine
# and its load.
#   bash solver/bench/bench_event_driven.sh [REPS] [SPACINGS] [RATES_MM_PER_S]
#   (defaults: 3, "0.002 0.0009", "2.5 1.25 0.625")
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
psm=${PSM_BUILD_DIR:-$root/build}/solver/psm
reps=${1:-3}
spacings=${2:-0.002 0.0009}
rates=${3:-2.5 1.25 0.625}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
case_file=$root/cases/dogbone-tension.yaml


source "$root/solver/bench/bench_lib.sh"
header bench_event_driven "$reps"
echo "| h [mm] | driver | rate [mm/s] | peak [kN/m] | vs rate-free | time to peak [s] | whole run [s] | events/s or steps |"
echo "|---|---|---|---|---|---|---|---|"
for h in $spacings; do
  common=(--set sweeps=[] --set particles.spacing="$h" --set solver.threads=1)
  for r in $(seq "$reps"); do
    "$psm" run "$case_file" "${common[@]}" --set solver.method=event-driven --out "$tmp/ed-$r" > /dev/null 2>&1
  done
  peak_ed=$(key "$tmp/ed-1" peak_force)
  ttp=$(for r in $(seq "$reps"); do key "$tmp/ed-$r" time_to_peak_seconds; done | stats %.3g)
  whole=$(for r in $(seq "$reps"); do key "$tmp/ed-$r" solve_seconds; done | stats %.3g)
  eps=$(for r in $(seq "$reps"); do key "$tmp/ed-$r" events_per_second; done | stats %.3g)
  printf "| %g | event-driven | — | %.2f | — | %s | %s | %s events/s (%s events) |\n" "$(awk -v h="$h" 'BEGIN{print h*1e3}')" \
    "$(awk -v p="$peak_ed" 'BEGIN{print p/1e3}')" "$ttp" "$whole" "$eps" "$(key "$tmp/ed-1" n_events)"
  for v in $rates; do
    for r in $(seq "$reps"); do
      # the top edge's velocity (boundary condition 2), the same end displacement (20 um)
      "$psm" run "$case_file" "${common[@]}" --set boundary_conditions.2.vy="$(awk -v v="$v" 'BEGIN{print v/1e3}')" \
        --set loading.duration="$(awk -v v="$v" 'BEGIN{print 2e-5/(v/1e3)}')" --out "$tmp/ex-$r" > /dev/null 2>&1
    done
    peak=$(key "$tmp/ex-1" peak_force)
    ttp=$(for r in $(seq "$reps"); do key "$tmp/ex-$r" time_to_peak_seconds; done | stats %.3g)
    whole=$(for r in $(seq "$reps"); do key "$tmp/ex-$r" solve_seconds; done | stats %.3g)
    printf "| %g | explicit | %s | %.2f | %+.2f %% | %s | %s | %s steps |\n" "$(awk -v h="$h" 'BEGIN{print h*1e3}')" "$v" \
      "$(awk -v p="$peak" 'BEGIN{print p/1e3}')" "$(awk -v p="$peak" -v q="$peak_ed" 'BEGIN{print 100*(p/q-1)}')" \
      "$ttp" "$whole" "$(key "$tmp/ex-1" explicit_steps)"
  done
done
echo "# load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
