#!/usr/bin/env bash
# The dependency direction, enforced (docs/architecture.md): every project include of a source
# file must name a layer its own layer may depend on; deal.II only in reference_fem/ (not in its
# deal.II-free constitutive model), CGAL only in common/mesh; the solver's numerical core
# (solver/model, integrators, failure) includes common/model, never the case input. A file belongs to the layer of the
# longest folder below that holds it (solver/failure before solver). Prints each violation as
# file:line: the include and what that layer may include; exit 1 if there is any.
# Usage: scripts/check_layering.sh [ROOT] (default: the checkout).
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}

common="common/io common/mesh common/expr common/norms common/model common/cases common/measure common/cli"
# The solver's numerical core (its model, integrators and failure) takes the model
# (common/model), never the case input, the CLI or the measurements.
core="common/io common/mesh common/expr common/norms common/model"
# layer (a folder) -> the layers its sources may include (besides itself); test sources may also
# include common/tests.
declare -A allowed=(
  [common/io]=""
  [common/expr]=""
  [common/model]=""
  [common/mesh]="common/io"
  [common/norms]="common/io common/mesh"
  [common/cases]="common/io common/mesh common/expr common/norms common/model"
  [common/measure]="common/io common/mesh common/model common/cases"
  [common/cli]="common/io common/mesh common/model common/cases"
  [solver/model]="$core"
  [solver/integrators]="$core solver/model"
  [solver/failure]="$core solver/model"
  [solver/drivers]="$common solver/model solver/integrators solver/failure"
  [solver]="$common solver/model solver/integrators solver/failure solver/drivers"
  [reference_fem]="$common"
  [adapters/lammps]="$common solver/model solver/integrators solver/failure solver/drivers"
  [verification]="common/io common/model common/cases"
)

# The layer of a path: the longest layer folder it lies in ("" if none).
layer_of() {
  local best="" l
  for l in "${!allowed[@]}"; do
    if [[ $1 == "$l"/* && ${#l} -gt ${#best} ]]; then best=$l; fi
  done
  echo "$best"
}

status=0
report() { echo "$1"; status=1; }
while IFS= read -r -d '' file; do
  rel=${file#"$root"/}
  layer=$(layer_of "$rel")
  [[ -n $layer ]] || continue
  n=0
  while IFS= read -r line; do
    n=$((n + 1))
    [[ $line =~ ^[[:space:]]*#[[:space:]]*include[[:space:]]*([\"<])([^\">]+) ]] || continue
    path=${BASH_REMATCH[2]}
    if [[ ${BASH_REMATCH[1]} == '<' ]]; then
      if [[ $path == deal.II/* && ( $layer != reference_fem || $rel == */mohr_coulomb.* ) ]]; then
        report "$rel:$n: <$path>: deal.II belongs to reference_fem/src (not its constitutive model)"
      fi
      if [[ $path == CGAL/* && $layer != common/mesh ]]; then
        report "$rel:$n: <$path>: CGAL belongs to common/mesh"
      fi
      continue
    fi
    if [[ $path == common/tests/* ]]; then
      [[ $rel == */tests/* ]] && continue
      report "$rel:$n: \"$path\": only test sources may include common/tests"
      continue
    fi
    target=$(layer_of "$path")
    [[ -z $target || $target == "$layer" ]] && continue
    ok=0
    for dep in ${allowed[$layer]}; do [[ $dep == "$target" ]] && ok=1; done
    ((ok)) || report "$rel:$n: \"$path\": $layer may include ${allowed[$layer]:-only its own headers}"
  done < "$file"
done < <(find "$root" -path "$root/build*" -prune -o \( -name '*.cpp' -o -name '*.h' \) -print0)
exit $status
