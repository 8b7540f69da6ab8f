# Shared by the driver benchmarks (bench_event_driven.sh, bench_ucs_time.sh); sourced, not run.
# key DIR NAME: a value of DIR/summary.json (flat JSON, one key a line).
key() { sed -n "s/^  \"$2\": \\(.*\\),\$/\\1/p" "$1/summary.json" | tr -d '"'; }
# stats FORMAT: "median [min, max]" of the numbers on stdin, printf format FORMAT.
stats() { sort -g | awk -v f="$1" '{v[++n]=$1} END{m=(n%2)?v[(n+1)/2]:(v[n/2]+v[n/2+1])/2; printf f " [" f ", " f "]", m, v[1], v[n]}'; }
# header NAME REPS: the benchmark's machine, time and load lines.
header() {
  echo "# $1: $(date -u +%Y-%m-%dT%H:%MZ), $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
  echo "# load average before: $(cut -d' ' -f1-3 /proc/loadavg); $2 repetitions; median [min, max]"
}
