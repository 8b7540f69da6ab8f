#pragma once
// Regression baselines: the quantities (and curves) of a selection of runs, stored as small
// YAML files under verification/baselines/<name>/, and their comparison, quantity by quantity,
// with a tolerance per quantity (verification/tolerances.yaml). A baseline never passes what it
// did not compare: every file must match its run, every stored quantity must be there now, every
// quantity the run reports must be stored, the status must be the same, a stored curve must be
// matched by a curve (docs/harness.md).
#include "verification/src/runner.h"

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace psm::verification {

struct Tolerance {
  double rel = 0.0;
  double abs = 0.0;
};

/// The name a curve's difference goes by in the comparison (and in a tolerance rule's match).
inline constexpr const char* kCurveKey = "curve (relative L2)";

/// One rule of tolerances.yaml: for a quantity whose name contains `match`, of a run whose
/// stored quantities include every name of `runs_with` (any run if empty).
struct ToleranceRule {
  std::string match;
  std::vector<std::string> runs_with;
  Tolerance tolerance;
  /// false (`compare: false`): the quantity is listed as not compared (decided by round-off in
  /// these runs), never as ok, and not counted among the compared ones.
  bool compared = true;
};

struct Tolerances {
  Tolerance fallback{1e-9, 1e-12};
  std::vector<ToleranceRule> rules; ///< the first rule that applies decides
  std::vector<std::string> ignore;  ///< keys containing these are not compared
  double curve_rel_l2 = 1e-2;       ///< relative L2 difference of two curves (curve_difference)
  /// The rule for quantity `key` of a run with the stored quantities `run` (nullptr: fallback).
  const ToleranceRule* rule_for(const std::string& key,
                                const std::map<std::string, double>& run) const;
  /// The rule for the curve of a run (its quantity name: kCurveKey), nullptr: curve_rel_l2.
  const ToleranceRule* curve_rule(const std::map<std::string, double>& run) const;
  bool ignored(const std::string& key) const;
};
/// Throws std::runtime_error naming the file and the key for a malformed file.
Tolerances load_tolerances(const std::string& path);

/// One baseline file: the run it holds and what that run gave.
struct BaselineFile {
  std::string path;
  RunSpec spec;
  std::string status, build;
  std::map<std::string, double> quantities;
  std::optional<std::string> curve; ///< path of its curve.csv copy, if stored
};
/// Reads every <id>.yaml of a baseline folder, in name order. Throws std::runtime_error naming
/// the file for a file that does not parse, has an unknown key or a value that is not a number,
/// whose name is not the id of the run it holds (a renamed file, or an edited case, solver or
/// override), or a curve file without its baseline file.
std::vector<BaselineFile> load_baseline(const std::string& dir);

/// Writes one file per run (solver, case, overrides, status, numeric quantities that tol does
/// not ignore) and copies its curve.csv.
void save_baseline(const std::string& dir, const std::vector<RunOutcome>& runs,
                   const Tolerances& tol);

struct Difference {
  std::string run, quantity;
  double baseline = 0.0, now = 0.0, change = 0.0; ///< change: relative (or absolute if base 0)
  Tolerance tolerance;
  bool regression = false;
  std::string note;
};
/// Compares the outcomes (one per baseline file, in the same order) with the baseline files.
std::vector<Difference> compare_baseline(const std::vector<BaselineFile>& files,
                                         const std::vector<RunOutcome>& runs,
                                         const Tolerances& tol);
/// The table; its last line counts the quantities compared and the regressions.
std::string format_differences(const std::vector<Difference>& d, bool only_changed);

/// Relative difference of two force-displacement curves. Where the baseline's displacement is
/// strictly monotone the common axis is displacement: the force now, interpolated at each
/// baseline displacement (a baseline point outside the range reached now counts as its whole
/// force), against the baseline force, in the L2 norm relative to the baseline's. Otherwise (a
/// snap-back traced by events) the common axis is the sample index: both curves must have the
/// same number of points, and the larger of the relative L2 differences of force and of
/// displacement is returned. Infinity when the curves cannot be compared.
double curve_difference(const std::vector<double>& d_base, const std::vector<double>& f_base,
                        const std::vector<double>& d_now, const std::vector<double>& f_now);

} // namespace psm::verification
