#pragma once
// Runs solver processes (the registry's command lines, verification/solvers.yaml) for run specs,
// in parallel over runs, each in its own folder of a run store with its log; a run that fails,
// crashes or times out is recorded and the others go on. A run's folder holds `run.key` (what the
// run is: solver executable, case file contents, every override) and `outcome.yaml` (status, error,
// seconds), so a later invocation with `reuse` takes a finished run whose key matches instead of
// running it again, and two processes that need the same run do it once (a lock per run). A psm_fem
// run on N > 1 MPI ranks is started as `mpirun --allow-run-as-root --oversubscribe -np N psm_fem
// ...`, N part of its id and key. Children run in their own process group and die with the harness
// (docs/harness.md).
#include "verification/src/checks.h"
#include "verification/src/summary_schema.h"

#include <optional>
#include <string>
#include <vector>

namespace psm::verification {

struct RunnerOptions {
  std::string build_dir; ///< the build folder: {build} of the registry's command lines
  /// summary.json of every run must validate against it (none: not validated)
  std::optional<SummarySchema> schema;
  std::string cases_dir; ///< cases/
  std::string runs_dir;  ///< the run store: one folder per run below it
  int jobs = 2;
  bool reuse = false;   ///< take a finished run whose run.key matches
  bool progress = true; ///< runs done/total, elapsed, estimate on stderr
  std::vector<std::pair<std::string, std::string>> extra_overrides; ///< --set for every run
  /// --ranks: MPI ranks of every run of an `mpi: true` solver whose spec states none (0: none
  /// given, one process)
  int ranks = 0;
  std::string mpiexec; ///< the MPI launcher (mpirun) for runs on more than one rank
};

struct RunOutcome {
  RunSpec spec;      ///< as asked (a baseline or check names this one)
  RunSpec effective; ///< spec plus the extra overrides and the ranks: what was run
  std::string dir;
  RunSummary summary; ///< summary.json, or status/error when the run failed
  double seconds = 0.0;
  bool reused = false; ///< taken from the store, not run now
};

/// Runs each spec once (duplicates are run once), `timeouts[i]` seconds at most for spec i.
/// If the harness is interrupted (interrupted() below), the runs in progress are ended, recorded
/// with status `interrupted`, and the runs not yet started get that status too.
std::vector<RunOutcome> run_all(const std::vector<RunSpec>& specs,
                                const std::vector<double>& timeouts, const RunnerOptions& opt);

/// SIGINT / SIGTERM: the handler only records the signal; run_all ends its children.
void install_interrupt_handlers();
int interrupted(); ///< the signal number, 0 if none

} // namespace psm::verification
