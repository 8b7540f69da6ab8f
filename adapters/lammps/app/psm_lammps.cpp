// psm_lammps: the LAMMPS adapter's command line (docs/solver-contract.md: the contract it keeps).
//   psm_lammps run CASE.yaml [--set key=value]... [--out DIR] [--threads N]
//   psm_lammps data CASE.yaml [--set key=value]... --out DIR   (network.data, in.lammps only)
// Exit status: 0 success, 1 the run failed (LAMMPS failed or did not reach equilibrium), 2 bad
// input or usage (a case the adapter does not model, named by its key).
#include "adapters/lammps/src/run_lammps.h"
#include "common/cli/cli.h"
#include "common/io/atomic_file.h"
#include "solver/drivers/run_case.h"

#include <chrono>
#include <iostream>
#include <optional>
#include <stdexcept>

namespace {

using namespace psm;

constexpr const char* kUsage =
    "usage:\n"
    "  psm_lammps run CASE.yaml [--set key=value]... [--out DIR] [--threads N]\n"
    "      the case as a LAMMPS bonded network, minimised to static equilibrium; results in DIR\n"
    "  psm_lammps data CASE.yaml [--set key=value]... --out DIR\n"
    "      the LAMMPS data file and input script only (DIR/network.data, DIR/in.lammps)\n";

int run(int argc, char** argv) {
  const cli::CommandLine a = cli::parse_command_line(argc, argv, true);
  if (a.command != "run" && a.command != "data")
    throw std::invalid_argument("unknown command '" + a.command + "' (valid: run, data)");
  if (a.case_file.empty()) throw std::invalid_argument("missing CASE.yaml");
  if (a.command == "data" && a.out.empty()) throw std::invalid_argument("data needs --out DIR");
  const auto t0 = std::chrono::steady_clock::now();
  const cases::CaseSpec spec =
      cases::load_case(a.case_file, a.overrides, solver::solver_registries());
  io::Summary summary;
  cli::run_into_folder(
      a.out, spec.name,
      [&](const std::string& dir) {
        if (dir.empty()) throw std::invalid_argument("run needs --out DIR (LAMMPS works in it)");
        lammps::run_case(spec, dir, a.command == "data", summary);
        summary.set("wall_seconds",
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        if (a.command == "run") io::write_file_atomic(dir + "/summary.json", summary.to_json());
      },
      [&] { return summary; });
  std::cout << spec.name << " -> " << a.out << "\n";
  for (const auto& [k, v] : summary.entries())
    std::cout << "  " << k << ": " << io::Summary::format(v) << "\n";
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  return psm::cli::run_command_line("psm_lammps", kUsage, [&] { return run(argc, argv); });
}
