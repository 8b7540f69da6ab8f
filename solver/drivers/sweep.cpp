// A case's sweeps on the particle-spring solver: common/cases/sweep.h with a CaseRun per variant.
#include "common/cases/sweep.h"

#include "common/cli/cli.h"
#include "solver/drivers/run_case.h"

#include <optional>

namespace psm::solver {

std::vector<io::Summary> run_sweep(const std::string& case_file,
                                   const std::vector<cases::Override>& overrides,
                                   const std::string& out_dir, bool verbose) {
  const cases::Registries reg = solver_registries();
  const auto one = [&](const std::vector<cases::Override>& all, const std::string& dir,
                       const std::string& variant_id, io::Summary& partial) {
    const cases::CaseSpec spec = cases::load_case(case_file, all, reg);
    std::optional<CaseRun> run;
    try {
      cli::run_into_folder(
          dir, spec.name,
          [&](const std::string& d) { run.emplace(spec, d, variant_id), run->run(); },
          [&] {
            io::Summary f = run ? run->summary() : io::Summary();
            f.set("variant", variant_id);
            return f;
          });
    } catch (...) {
      if (run) partial = run->summary();
      throw;
    }
    return run->summary();
  };
  return cases::run_sweep(case_file, overrides, reg, out_dir, verbose, "particle-spring solver",
                          "psm sweep", one);
}

} // namespace psm::solver
