#!/usr/bin/env bash
# Benchmark of psm_fem's elastic solve (not a test): five-distributions on the hex lattice at
# spacings giving about 1e5, 1e6 and 4e6 dofs; the serial code (UMFPACK up to 2e5 dofs, CG + AMG)
# and the distributed code on 1 and 2 MPI ranks (CG + AMG); REPS runs each. Per run: the set-up,
# assembly and solve times from summary.json, CG iterations, peak resident memory of each rank
# (/usr/bin/time), and the machine's load before the run.
#   reference_fem/bench/bench_fem.sh [BUILD_DIR]   -> bench-fem/runs.csv, bench-fem/table.md
# Environment: PSM_BENCH_REPS (3), PSM_BENCH_SPACINGS ("7e-4 2.15e-4 1.07e-4" [m]),
# PSM_BENCH_OUT (bench-fem), PSM_BENCH_DIRECT_MAX_DOFS (2e5); PSM_BENCH_TABLE_ONLY=1 writes the
# table from an existing runs.csv (of runs made in several sessions) without running anything.
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$root/build}
fem=$build/reference_fem/psm_fem
out=${PSM_BENCH_OUT:-bench-fem}
reps=${PSM_BENCH_REPS:-3}
spacings=${PSM_BENCH_SPACINGS:-7e-4 2.15e-4 1.07e-4}
direct_max=${PSM_BENCH_DIRECT_MAX_DOFS:-200000}
export OMPI_MCA_pml=${OMPI_MCA_pml:-ob1}
mkdir -p "$out"
csv=$out/runs.csv
if [[ ${PSM_BENCH_TABLE_ONLY:-0} != 1 ]]; then
  echo "spacing,config,rep,n_dofs,setup_s,assemble_s,solve_s,cg_iterations,wall_s,rss_max_mb,rss_sum_mb,load1,partition_s,distribute_s" > "$csv"
fi

value() { # value FILE KEY: a number of a flat summary.json (empty if absent)
  sed -n "s/^  \"$2\": \([-0-9.eE+]*\),\{0,1\}$/\1/p" "$1"
}

one_run() { # one_run SPACING CONFIG REP
  local h=$1 config=$2 rep=$3 dir=$out/run-$1-$2-$3 ranks=0 solver=cg-amg
  case $config in
    serial-direct) solver=direct ;;
    serial-cg) ;;
    np*) ranks=${config#np} ;;
  esac
  rm -rf "$dir" && mkdir -p "$dir"
  local load1 args
  load1=$(cut -d' ' -f1 /proc/loadavg)
  args=(run "$root/cases/five-distributions.yaml" --set particles.distribution=hex
        --set "particles.spacing=$h" --set "fem.linear_solver=$solver" --out "$dir/result")
  local start end
  start=$(date +%s.%N)
  if [[ $ranks -eq 0 ]]; then
    /usr/bin/time -f %M -o "$dir/rss.0" "$fem" "${args[@]}" > "$dir/log" 2>&1
  else
    mpirun --allow-run-as-root --oversubscribe -np "$ranks" sh -c \
      '/usr/bin/time -f %M -o "$0/rss.$OMPI_COMM_WORLD_RANK" "$@"' "$dir" "$fem" "${args[@]}" \
      > "$dir/log" 2>&1
  fi
  end=$(date +%s.%N)
  local s=$dir/result/summary.json rss_max rss_sum
  rss_max=$(cat "$dir"/rss.* | awk '{m = $1 > m ? $1 : m} END {printf "%.0f", m / 1024}')
  rss_sum=$(cat "$dir"/rss.* | awk '{s += $1} END {printf "%.0f", s / 1024}')
  echo "$h,$config,$rep,$(value "$s" n_dofs),$(value "$s" setup_seconds),$(value "$s" static_assemble_seconds),$(value "$s" static_solve_seconds),$(value "$s" cg_iterations),$(awk -v a="$start" -v b="$end" 'BEGIN {printf "%.2f", b - a}'),$rss_max,$rss_sum,$load1,$(value "$s" partition_seconds),$(value "$s" distribute_seconds)" >> "$csv"
  tail -1 "$csv"
}

[[ ${PSM_BENCH_TABLE_ONLY:-0} == 1 ]] && reps=0
for h in $spacings; do
  for rep in $(seq 1 "$reps"); do
    configs="serial-cg np1 np2"
    # UMFPACK only where it fits (measured: 70 s and 2.3 GB at 5e5 dofs)
    n=$(awk -v h="$h" 'BEGIN {printf "%.0f", 2 * 0.02 / (h * h * sqrt(3) / 2)}')
    [[ $n -le $direct_max ]] && configs="serial-direct $configs"
    for c in $configs; do one_run "$h" "$c" "$rep"; done
  done
done

# Median and range of each (spacing, configuration).
summarise() { # summarise < rows of one (spacing, configuration)
  awk -F, '
    function med(a, n,   i, j, t) { for (i = 1; i <= n; ++i) for (j = i + 1; j <= n; ++j)
        if (a[j] < a[i]) { t = a[i]; a[i] = a[j]; a[j] = t }
      return n % 2 ? a[(n + 1) / 2] : (a[n / 2] + a[n / 2 + 1]) / 2 }
    { ++n; dofs = $4; c = $2; su[n] = $5; as[n] = $6; so[n] = $7; it = $8 == "" ? "—" : $8
      wa[n] = $9; rm[n] = $10; rs[n] = $11; l[n] = $12 }
    END { if (n == 0) exit
      msu = med(su, n); mas = med(as, n); mwa = med(wa, n); mrm = med(rm, n); mrs = med(rs, n)
      mso = med(so, n); med(l, n) # med() sorts: so[1], so[n] and l[1], l[n] are the ranges
      printf "| %s | %s | %d | %.2f s | %.2f s | %.2f s (%.2f–%.2f) | %s | %.1f s | %d / %d MB | %.1f–%.1f |\n",
        dofs, c, n, msu, mas, mso, so[1], so[n], it, mwa, mrm, mrs, l[1], l[n] }'
}
{
  echo "| dofs | configuration | runs | set-up | assembly | solve (median, range) | CG iterations | wall | peak memory (largest rank / sum) | load |"
  echo "|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|"
  for h in $spacings; do
    for c in serial-direct serial-cg np1 np2; do
      { grep "^$h,$c," "$csv" || true; } | summarise
    done
  done
} > "$out/table.md"
cat "$out/table.md"
