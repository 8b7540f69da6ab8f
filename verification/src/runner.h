#pragma once
// Runs solver processes (psm, psm_fem) for run specs, in parallel over runs, each in its own
// folder with its log; a run that fails, crashes or times out is recorded and the others go on.
#include <string>
#include <vector>

#include "verification/src/checks.h"

namespace psm::verify {

struct RunnerOptions {
  std::string bin_dir;    ///< where psm and psm_fem are (build/solver, build/reference_fem)
  std::string fem_bin_dir;
  std::string cases_dir;  ///< cases/
  std::string out_dir;    ///< one folder per run below it
  int jobs = 2;
  bool reuse = false;     ///< keep a run whose summary.json already exists
  bool progress = true;   ///< runs done/total, elapsed, estimate on stderr
  std::vector<std::pair<std::string, std::string>> extra_overrides;  ///< --set for every run
};

struct RunOutcome {
  RunSpec spec;
  std::string dir;
  Summary summary;  ///< summary.json, or status/error when the run failed
  double seconds = 0.0;
};

/// Runs each spec once (duplicates are run once), `timeouts[i]` seconds at most for spec i.
std::vector<RunOutcome> run_all(const std::vector<RunSpec>& specs,
                                const std::vector<double>& timeouts, const RunnerOptions& opt);

}  // namespace psm::verify
