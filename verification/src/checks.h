#pragma once
// Declared acceptance checks (verification/checks.yaml): each a one-line requirement, the runs it
// needs (case, solver, overrides, one run per point of `for_each`), the quantity read from each
// run's summary.json, the comparison, its tolerance, and where the expected value comes from.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace psm::verify {

/// One run of a solver on a case with overrides; its folder name is derived from these.
struct RunSpec {
  std::string solver;  ///< psm | psm_fem
  std::string case_name;
  std::vector<std::pair<std::string, std::string>> overrides;  ///< key, value (in order)
  std::string id() const;  ///< solver/case/k=v,... made file-name safe
};

struct Expectation {
  enum class Kind {
    at_most,
    at_least,
    near,
    greater_than_reference,
    less_than_reference,
    fails_with  ///< the run must fail, its error containing `text` (a guard that should fire)
  };
  Kind kind = Kind::at_most;
  double value = 0.0;    ///< bound or expected value
  double rel_tol = 0.0;  ///< near: |x - value| <= rel_tol |value| + abs_tol
  double abs_tol = 0.0;
  std::optional<RunSpec> reference;  ///< for the *_reference kinds (and near, if set); it takes
                                     ///< the same for_each value as the run it is compared with
  std::string reference_quantity;    ///< defaults to the check's quantity
  std::string text;                  ///< fails_with
};

struct Check {
  std::string id;
  std::string requirement;  ///< "shall ..."
  std::string label;        ///< quick | full
  std::string source;       ///< where the expected value comes from
  std::vector<RunSpec> runs;        ///< expanded from case/solver/set/for_each
  std::vector<RunSpec> references;  ///< one per run where expect.reference is set
  std::string quantity;
  Expectation expect;
  double timeout_seconds = 600.0;
};

/// Parses checks.yaml; throws std::runtime_error naming the file, the check and the key.
std::vector<Check> load_checks(const std::string& path);

/// The flat summary of a run (summary.json read as YAML, a superset of JSON).
using Summary = std::map<std::string, std::string>;
Summary read_summary(const std::string& path);  ///< throws if missing or malformed
std::optional<double> number(const Summary& s, const std::string& key);

struct Verdict {
  bool passed = false;
  std::string detail;  ///< one line per run: value, bound, margin
};
/// Judges one check given the summaries of its runs (same order as check.runs) and of their
/// reference runs (check.references; empty if none). A missing quantity or a failed run fails.
Verdict judge(const Check& check, const std::vector<Summary>& runs,
              const std::vector<Summary>& references);

}  // namespace psm::verify
