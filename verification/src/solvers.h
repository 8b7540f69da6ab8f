#pragma once
// The solver registry (verification/solvers.yaml, docs/solver-contract.md): the programs the
// harness can run, each with its command line as a template, the programs it needs beyond its own
// (missing: the solver is not available, its checks are skipped) and the case features it supports
// (a case with a feature it lacks is "not applicable" for it). Nothing in the harness names a
// solver.
#include <map>
#include <string>
#include <vector>

namespace psm::verification {

/// The placeholders of a command template: {build} (the build folder), {case} (the case file),
/// {out} (the run folder), {threads} (the thread count of one run) and {set} (one `--set k=v`
/// pair of arguments per override; a whole argument of its own).
inline const std::vector<std::string> kPlaceholders = {"build", "case", "out", "threads", "set"};

/// The features a case can ask of a solver, derived from the case (case_features).
inline const std::vector<std::string> kCaseFeatures = {"elastic", "failure", "displacement-control",
                                                       "inclusions", "cst-comparison"};

struct SolverEntry {
  std::string name;
  std::string description;
  std::vector<std::string> command;           ///< argument templates; the first is the executable
  std::vector<std::string> requires_programs; ///< a path (with '/') or a name looked up on PATH
  std::vector<std::string> features;          ///< of kCaseFeatures
  std::string label;                          ///< an extra CTest label for its checks ("" none)
  bool mpi = false; ///< runs on MPI ranks (`ranks:` of a check, psm_verify --ranks)
};

struct SolverRegistry {
  std::string file;
  std::vector<SolverEntry> solvers;
  const SolverEntry* find(const std::string& name) const; ///< nullptr if none
  std::string names() const;                              ///< "psm, psm_fem, ..."
  /// The entry of `name`; throws std::invalid_argument "'name' is not a solver of FILE (valid:
  /// ...)" when there is none.
  const SolverEntry& at(const std::string& name) const;
};

/// Parses a registry file. Throws std::runtime_error naming the file, the solver and the key for
/// an unknown key, a missing command, an unknown placeholder, {set} inside an argument, an
/// unknown feature or a name used twice.
SolverRegistry load_solver_registry(const std::string& path);

/// The registry the harness uses: verification/solvers.yaml of the source tree unless
/// use_solver_registry() named another file (psm_verify --solvers FILE).
const SolverRegistry& solver_registry();
void use_solver_registry(const std::string& path);

/// The values of the placeholders for one run.
struct CommandValues {
  std::string build, case_file, out;
  int threads = 1;
  std::vector<std::pair<std::string, std::string>> overrides;
};
/// The command line of a run: the templates with their placeholders replaced.
std::vector<std::string> expand_command(const SolverEntry& s, const CommandValues& v);

/// "" when every required program is there; else why not ("lmp not found on PATH").
std::string unavailable_reason(const SolverEntry& s, const std::string& build);
/// The program a requirement names: the path itself, or the first match on PATH ("" if none).
std::string find_program(const std::string& name_or_path, const std::string& build);

/// The features a case (with overrides) asks for, of kCaseFeatures. Throws what the case loader
/// throws (cases::CaseError) for a case that does not load.
std::vector<std::string> case_features(const std::string& case_file,
                                       const std::vector<std::pair<std::string, std::string>>& set);
/// The features of `wanted` that s does not support ("" none), comma-separated.
std::string missing_features(const SolverEntry& s, const std::vector<std::string>& wanted);

} // namespace psm::verification
