#!/usr/bin/env bash
# The dependency direction, enforced (docs/architecture.md): every project include of a source
# file must name a layer its own layer may depend on; deal.II only in reference_fem/ (not in its
# deal.II-free constitutive model), CGAL only in common/mesh, and the solver's numerical core
# headers include common/model, not common/case. Prints each violation as
# file:line: the include and what that layer may include; exit 1 if there is any.
# Usage: scripts/check_layering.sh [ROOT] (default: the checkout).
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}

# layer (a folder) -> the layers its sources may include (besides itself); test sources may also
# include common/tests.
declare -A allowed=(
  [common/io]=""
  [common/expr]=""
  [common/model]=""
  [common/mesh]="common/io"
  [common/norms]="common/io common/mesh"
  [common/case]="common/io common/mesh common/expr common/norms common/model"
  [common/measure]="common/io common/mesh common/model common/case"
  [common/cli]="common/io common/mesh common/model common/case"
  [solver]="common/io common/mesh common/expr common/norms common/model common/case common/measure common/cli"
  [reference_fem]="common/io common/mesh common/expr common/norms common/model common/case common/measure common/cli"
  [adapters/lammps]="common/io common/mesh common/expr common/norms common/model common/case common/measure common/cli solver"
  [verification]="common/io common/model common/case"
)

# The solver's numerical core: it takes the model (common/model), never the case input.
core='^solver/src/(spring_model|elasticity|failure_criteria|explicit_solver|static_solver|quasi_static|event_driven)\.h$'

status=0
report() { echo "$1"; status=1; }
for layer in "${!allowed[@]}"; do
  [[ -d $root/$layer ]] || continue
  while IFS= read -r -d '' file; do
    rel=${file#"$root"/}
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
      target=""
      for other in "${!allowed[@]}"; do
        [[ $path == "$other"/* ]] && target=$other
      done
      [[ $path == common/tests/* ]] && target=common/tests
      [[ -z $target || $target == "$layer" ]] && continue
      if [[ $target == common/tests && $rel == */tests/* ]]; then continue; fi
      if [[ $target == common/case && $rel =~ $core ]]; then
        report "$rel:$n: \"$path\": the numerical core includes common/model, not the input (common/case)"
        continue
      fi
      ok=0
      for dep in ${allowed[$layer]}; do [[ $dep == "$target" ]] && ok=1; done
      ((ok)) || report "$rel:$n: \"$path\": $layer may include ${allowed[$layer]:-only its own headers}"
    done < "$file"
  done < <(find "$root/$layer" \( -name '*.cpp' -o -name '*.h' \) -print0)
done
exit $status
