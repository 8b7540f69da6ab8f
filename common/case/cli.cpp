#include "common/case/cli.h"

#include <iostream>
#include <stdexcept>

#include "common/case/case_spec.h"
#include "common/mesh/mesh.h"

namespace psm::cases {

CommandLine parse_command_line(int argc, char** argv, bool accepts_threads) {
  CommandLine a;
  if (argc < 2) throw std::invalid_argument("no command");
  a.command = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--set") a.overrides.push_back(parse_override(value()));
    else if (arg == "--out") a.out = value();
    else if (arg == "--threads" && accepts_threads) {
      const std::string v = value();
      try {
        a.threads = std::stoi(v);
      } catch (const std::exception&) {
        throw std::invalid_argument("--threads " + v + ": not a whole number");
      }
      if (a.threads < 1) throw std::invalid_argument("--threads " + v + ": must be >= 1");
    } else if (!arg.empty() && arg[0] == '-') throw std::invalid_argument("unknown option " + arg);
    else if (a.case_file.empty()) a.case_file = arg;
    else throw std::invalid_argument("unexpected argument " + arg);
  }
  return a;
}

int run_command_line(const std::string& program, const std::string& usage,
                     const std::function<int()>& body) {
  try {
    return body();
  } catch (const std::invalid_argument& e) {  // the command line itself
    std::cerr << program << ": " << e.what() << "\n" << usage;
    return 2;
  } catch (const CaseError& e) {  // names file, key, value and the valid range
    std::cerr << program << ": " << e.what() << "\n";
    return 2;
  } catch (const mesh::MeshError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {  // a run that failed (guard, no convergence, I/O)
    std::cerr << program << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace psm::cases
