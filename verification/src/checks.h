#pragma once
// Declared acceptance checks (verification/checks.yaml): each a one-line requirement, the runs it
// needs (case, solver, overrides, one run per point of `for_each`), the quantity read from each
// run's summary.json, one comparison with its tolerance, and where the expected value comes from.
// The file is parsed strictly: an unknown key, a second comparison, a tolerance that its
// comparison does not use or a reference that is not a run are errors naming the file, the check
// and the key (docs/harness.md).
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace psm::verification {

/// The most MPI ranks a run may ask for (`ranks:`, `--ranks`).
inline constexpr int kMaxRanks = 64;

/// One run of a solver on a case with overrides; its folder name is derived from these.
struct RunSpec {
  std::string solver; ///< a name of the solver registry (verification/solvers.yaml)
  std::string case_name;
  std::vector<std::pair<std::string, std::string>> overrides; ///< key, value (in order)
  /// MPI ranks of a psm_fem run: 0 not stated (one process, or psm_verify --ranks), 1 one
  /// process without mpirun, N > 1 `mpirun -np N` (docs/harness.md).
  int ranks = 0;
  /// A repetition of the same run, to time it again (studies' `repeat`): 0 is the run itself, N > 0
  /// its own folder `__rep-N` (the same results, another timing).
  int repetition = 0;
  /// solver__case__k-v...[__ranks-N for N > 1][__rep-N for N > 0] made file-name safe
  std::string id() const;
};

/// `text` as a rank count: a whole number from 1 to kMaxRanks; throws std::invalid_argument
/// "'text' (valid: a whole number from 1 to 64)".
int parse_ranks(const std::string& text);

struct Expectation {
  enum class Kind {
    at_most,
    at_least,
    between, ///< lo <= x <= hi
    near,
    greater_than_reference,
    less_than_reference,
    fails_with, ///< the run must fail, its error containing `text` (a guard that should fire)
    rate ///< the observed order of convergence over the for_each axis lies in [value, upper]: of
         ///< the quantity itself (an error), or of its gap |x - r| / |r| to the reference
  };
  Kind kind = Kind::at_most;
  double value = 0.0;   ///< bound or expected value (between: lo)
  double upper = 0.0;   ///< between: hi
  double rel_tol = 0.0; ///< near: |x - value| <= rel_tol |value| + abs_tol
  double abs_tol = 0.0;
  std::optional<RunSpec> reference; ///< for the *_reference kinds (and near, if set); it takes
                                    ///< the same for_each value as the run it is compared with
  std::string reference_quantity;   ///< defaults to the check's quantity
  std::string text;                 ///< fails_with
};

struct Check {
  std::string id;
  std::string requirement;         ///< "shall ..."
  std::string label;               ///< quick | full
  std::string source;              ///< where the expected value comes from
  std::vector<RunSpec> runs;       ///< expanded from case/solver/set/for_each
  std::vector<RunSpec> references; ///< one per run where expect.reference is set
  std::string quantity;
  Expectation expect;
  std::string axis;                ///< the for_each key
  std::vector<double> axis_values; ///< its values where they are numbers (rate checks)
  double timeout_seconds = 600.0;
  /// Solvers its runs and references use (to skip the check where one is not available).
  std::vector<std::string> solvers() const;
};

/// Parses checks.yaml; throws std::runtime_error naming the file, the check and the key.
std::vector<Check> load_checks(const std::string& path);

/// The flat summary of a run (summary.json read as YAML, a superset of JSON).
using RunSummary = std::map<std::string, std::string>;
RunSummary read_summary(const std::string& path); ///< throws if missing or malformed
std::optional<double> number(const RunSummary& s, const std::string& key);
/// A number written as text, parsed whole ("1e-3" yes, "1e-3x" or "banana" no).
std::optional<double> parse_number(const std::string& text);
/// The first of `keys` that is not in `valid` (empty if none), and in *message "unknown key
/// (valid: a, b, ...)": the one wording of the harness's files for an unknown key.
std::string unknown_key(const std::vector<std::string>& keys, const std::vector<std::string>& valid,
                        std::string* message);

struct Verdict {
  bool passed = false;
  std::string detail; ///< one line per run: value, bound, margin
};
/// Judges one check given the summaries of its runs (same order as check.runs) and of their
/// reference runs (check.references; empty if none). A missing quantity or a failed run fails,
/// and so does a check with no run to judge.
Verdict judge(const Check& check, const std::vector<RunSummary>& runs,
              const std::vector<RunSummary>& references);

} // namespace psm::verification
