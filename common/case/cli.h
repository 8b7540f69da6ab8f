#pragma once
// The exit protocol of the command-line programs (psm, psm_fem): bad usage or bad input exits 2
// with a message naming the file, key and value (and the usage for a bad command line); any
// other failure, the solvers' stability guard included, exits 1.
#include <functional>
#include <string>

namespace psm::cases {

/// Runs `body` and returns its exit status; an exception becomes a message on stderr prefixed
/// with `program` and the status above.
int run_command_line(const std::string& program, const std::string& usage,
                     const std::function<int()>& body);

}  // namespace psm::cases
