#!/usr/bin/env bash
# layering.catches (CTest): check_layering.sh shall fail on a tree whose sources include against
# the dependency direction, naming each file, line and include, and pass on the same tree fixed.
# The solver's own layers count: its model may not include its drivers, its integrators not the
# case input.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tree=$(mktemp -d)
trap 'rm -rf "$tree"' EXIT
mkdir -p "$tree"/common/mesh "$tree"/solver/model "$tree"/solver/integrators "$tree"/solver/src "$tree"/reference_fem/src "$tree"/verification/src
printf '#include "common/io/curve.h"\n#include "solver/model/spring_model.h"\n' > "$tree"/common/mesh/a.cpp
printf '#include <deal.II/grid/tria.h>\n' > "$tree"/solver/src/b.cpp
printf '#include <deal.II/base/point.h>\n' > "$tree"/reference_fem/src/mohr_coulomb.cpp
printf '#include "reference_fem/src/fem_problem.h"\n' > "$tree"/verification/src/c.cpp
printf '#include "solver/drivers/run_case.h"\n' > "$tree"/solver/model/d.cpp
printf '#include "common/cases/scene.h"\n' > "$tree"/solver/integrators/static_solver.h
if out=$(bash "$here"/check_layering.sh "$tree"); then
  echo "check_layering.sh passed a tree with six violations"; exit 1
fi
for expected in 'common/mesh/a.cpp:2: "solver/model/spring_model.h"' 'solver/src/b.cpp:1: <deal.II' \
                'reference_fem/src/mohr_coulomb.cpp:1: <deal.II' 'verification/src/c.cpp:1:' \
                'solver/model/d.cpp:1: "solver/drivers/run_case.h"' \
                'solver/integrators/static_solver.h:1: "common/cases/scene.h"'; do
  grep -qF "$expected" <<< "$out" || { echo "missing: $expected"; echo "$out"; exit 1; }
done
[[ $(wc -l <<< "$out") -eq 6 ]] || { echo "expected 6 violations:"; echo "$out"; exit 1; }
rm "$tree"/common/mesh/a.cpp "$tree"/solver/src/b.cpp "$tree"/reference_fem/src/mohr_coulomb.cpp \
   "$tree"/verification/src/c.cpp "$tree"/solver/model/d.cpp \
   "$tree"/solver/integrators/static_solver.h
printf '#include "common/io/curve.h"\n' > "$tree"/common/mesh/a.cpp
printf '#include "common/model/boundary.h"\n' > "$tree"/solver/integrators/static_solver.h
bash "$here"/check_layering.sh "$tree" || { echo "check_layering.sh failed a clean tree"; exit 1; }
echo "ok"
