#include "common/cli/cli.h"

#include "common/cases/case_spec.h"
#include "common/io/run_folder.h"
#include "common/mesh/mesh.h"

#include <iostream>
#include <stdexcept>

namespace psm::cli {

CommandLine parse_command_line(int argc, char** argv, bool accepts_threads, bool accepts_verbose) {
  CommandLine a;
  if (argc < 2) throw std::invalid_argument("no command");
  a.command = argv[1];
  for (int i = 2; i < argc; ++i) {
    const std::string arg = argv[i];
    const auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    if (arg == "--set")
      a.overrides.push_back(cases::parse_override(value()));
    else if (arg == "--out")
      a.out = value();
    else if (arg == "--verbose" && accepts_verbose)
      a.verbose = true;
    else if (arg == "--threads" && accepts_threads) {
      const std::string v = value();
      try {
        a.threads = std::stoi(v);
      } catch (const std::exception&) {
        throw std::invalid_argument("--threads " + v + ": not a whole number");
      }
      if (a.threads < 1) throw std::invalid_argument("--threads " + v + ": must be >= 1");
    } else if (!arg.empty() && arg[0] == '-')
      throw std::invalid_argument("unknown option " + arg);
    else if (a.case_file.empty())
      a.case_file = arg;
    else
      throw std::invalid_argument("unexpected argument " + arg);
  }
  return a;
}

void run_into_folder(const std::string& out, const std::string& case_name,
                     const std::function<void(const std::string& dir)>& run,
                     const std::function<io::Summary()>& summary) {
  if (out.empty()) {
    run("");
    return;
  }
  io::RunFolder folder(out);
  try {
    run(folder.path());
  } catch (const std::exception& e) {
    io::Summary s = summary();
    if (!s.find("case")) s.set("case", case_name);
    folder.fail(s, e.what());
    throw;
  }
  folder.commit();
}

int run_command_line(const std::string& program, const std::string& usage,
                     const std::function<int()>& body) {
  try {
    return body();
  } catch (const std::invalid_argument& e) { // the command line itself
    std::cerr << program << ": " << e.what() << "\n" << usage;
    return 2;
  } catch (const cases::CaseError& e) { // names file, key, value and the valid range
    std::cerr << program << ": " << e.what() << "\n";
    return 2;
  } catch (const io::OutputError& e) { // --out is not a folder this run can write
    std::cerr << program << ": " << e.what() << "\n";
    return 2;
  } catch (const mesh::MeshError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) { // a run that failed (guard, no convergence, I/O)
    std::cerr << program << ": " << e.what() << "\n";
    return 1;
  }
}

} // namespace psm::cli
