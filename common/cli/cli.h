#pragma once
// The exit protocol of the command-line programs (psm, psm_fem): bad usage or bad input exits 2
// with a message naming the file, key and value (and the usage for a bad command line); any
// other failure, the solvers' stability guard included, exits 1.
#include "common/cases/case_spec.h"
#include "common/io/summary.h"

#include <functional>
#include <string>
#include <vector>

namespace psm::cli {

/// `PROGRAM COMMAND [CASE.yaml] [--set key=value]... [--out PATH] [--threads N] [--verbose]`.
/// Throws std::invalid_argument (usage) for an unknown option, a missing value, a second
/// positional argument, --threads where `accepts_threads` is false or N is not a whole number
/// >= 1, or --verbose where `accepts_verbose` is false.
struct CommandLine {
  std::string command, case_file, out; ///< case_file, out: "" when not given
  std::vector<cases::Override> overrides;
  int threads = 0;      ///< 0: not given
  bool verbose = false; ///< the program's progress on stderr (psm_fem: its Newton iterations)
};
CommandLine parse_command_line(int argc, char** argv, bool accepts_threads,
                               bool accepts_verbose = false);

/// One run into the output folder `out` (io::RunFolder; "" : `run` gets "" and nothing is
/// written): the folder is checked and locked before the run, put in place when `run` returns,
/// and as failed (`summary()` with status failed and the error) when it throws, the exception
/// going on.
void run_into_folder(const std::string& out, const std::string& case_name,
                     const std::function<void(const std::string& dir)>& run,
                     const std::function<io::Summary()>& summary);

/// Runs `body` and returns its exit status; an exception becomes a message on stderr prefixed
/// with `program` and the status above.
int run_command_line(const std::string& program, const std::string& usage,
                     const std::function<int()>& body);

} // namespace psm::cli
