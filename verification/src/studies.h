#pragma once
// Declared studies (reports/studies.yaml): the runs a report section needs (cases x variants x
// solvers) and the quantities to collect from them, run through the harness's runner (in
// parallel, in the run store it shares with the checks) into one tidy CSV per study: a row per
// run, a column per override and per quantity (docs/harness.md, "Studies").
#include <string>
#include <vector>

#include "verification/src/runner.h"

namespace psm::verify {

struct Study {
  std::string id;
  std::string title;
  std::string label;                  ///< report | full
  std::vector<RunSpec> runs;          ///< every point of every run block's for_each product
  std::vector<std::string> columns;   ///< summary quantities, in order
  double timeout_seconds = 1800.0;
};

/// Parses a studies file; throws std::runtime_error naming the file, the study and the key for
/// an unknown key, a missing field, a for_each that is not a map of non-empty lists, or an id
/// used twice.
std::vector<Study> load_studies(const std::string& path);

/// The tidy table of a study: `solver`, `case`, one column per override key that any of its runs
/// sets (empty where a run does not), `status`, then the study's columns (empty where the run
/// has no such quantity). Values as the summaries wrote them.
std::string study_csv(const Study& study, const std::vector<RunOutcome>& outcomes);

}  // namespace psm::verify
