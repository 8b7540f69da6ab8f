#pragma once
// Regression baselines: the quantities (and curves) of a selection of runs, stored as small
// YAML files under verification/baselines/<name>/, and their comparison, quantity by quantity,
// with a tolerance per quantity (verification/tolerances.yaml).
#include <string>
#include <vector>

#include "verification/src/runner.h"

namespace psm::verify {

struct Tolerance {
  double rel = 0.0;
  double abs = 0.0;
};

struct Tolerances {
  Tolerance fallback{1e-9, 1e-12};
  std::vector<std::pair<std::string, Tolerance>> rules;  ///< first rule whose text is in the key
  std::vector<std::string> ignore;                       ///< keys containing these are not compared
  double curve_rel_l2 = 1e-2;  ///< |F - F_base|_2 / |F_base|_2 on the baseline's displacements
  Tolerance for_key(const std::string& key) const;
  bool ignored(const std::string& key) const;
};
Tolerances load_tolerances(const std::string& path);

/// Writes one file per run (solver, case, overrides, numeric quantities that tol does not
/// ignore) and copies curve.csv.
void save_baseline(const std::string& dir, const std::vector<RunOutcome>& runs,
                   const Tolerances& tol);

/// Run specs stored in a baseline folder (to rerun them).
std::vector<RunSpec> baseline_runs(const std::string& dir);

struct Difference {
  std::string run, quantity;
  double baseline = 0.0, now = 0.0, change = 0.0;  ///< change: relative (or absolute if base 0)
  Tolerance tolerance;
  bool regression = false;
  std::string note;
};
/// Compares the outcomes with the baseline in `dir`; every baseline quantity must be present.
std::vector<Difference> compare_baseline(const std::string& dir,
                                         const std::vector<RunOutcome>& runs,
                                         const Tolerances& tol);
std::string format_differences(const std::vector<Difference>& d, bool only_changed);

}  // namespace psm::verify
