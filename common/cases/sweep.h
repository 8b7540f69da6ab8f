#pragma once
// A case's sweeps, for both solvers (`psm sweep`, `psm_fem sweep`): every variant of the case's
// `sweeps` into OUT/<variant>/ (the variant id with `=` as `-`, `,` and `/` as `_`), and one
// table over all of them (OUT/table.csv, OUT/table.md). A variant that fails is recorded (status
// failed, error) and the others go on.
#include "common/cases/case_spec.h"
#include "common/io/summary.h"

#include <functional>
#include <string>
#include <vector>

namespace psm::cases {

/// One variant's run as the solver does it: the case loaded with `overrides` (the command
/// line's, then the variant's), run into `dir` ("" : no files) as variant `variant_id`; returns
/// its summary. On failure it throws, having set `partial` to what the run had (or nothing).
using RunVariant =
    std::function<io::Summary(const std::vector<Override>& overrides, const std::string& dir,
                              const std::string& variant_id, io::Summary& partial)>;

/// Runs every variant (progress on stderr where `verbose`); `solver` names the solver in
/// table.md ("particle-spring solver", "deal.II FEM") and `program` the command (`psm sweep`).
std::vector<io::Summary> run_sweep(const std::string& case_file,
                                   const std::vector<Override>& overrides,
                                   const Registries& registries, const std::string& out_dir,
                                   bool verbose, const std::string& solver,
                                   const std::string& program, const RunVariant& run);

/// Prints "N of M variants ok[; table in OUT/table.md]" on stdout; 1 if a variant failed, else 0
/// (the exit status of `psm sweep` and `psm_fem sweep`).
int report_sweep(const std::vector<io::Summary>& summaries, const std::string& out_dir);

/// The folder name of a variant: its id with `=` as `-`, `,` and `/` as `_`.
std::string variant_folder(const std::string& variant_id);

} // namespace psm::cases
