// psm_fem: the deal.II FEM reference's command line.
//   psm_fem run CASE.yaml [--set key=value]... [--out DIR] [--verbose]
//   psm_fem sweep CASE.yaml [--set key=value]... [--out DIR]   (as psm sweep; one process)
//   mpirun -np N psm_fem run CASE.yaml ...   (elasticity on N ranks)
// Exit status (as psm): 0 success, 1 a run failed (Newton after all cutbacks, solver), 2 bad
// input or usage; under mpirun every rank exits with the same status and only rank 0 prints.
#include "common/cases/case_spec.h"
#include "common/cases/sweep.h"
#include "common/cli/cli.h"
#include "common/mesh/mesh.h"
#include "reference_fem/src/fem_mpi.h"
#include "reference_fem/src/fem_problem.h"

#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace psm;

constexpr const char* kUsage =
    "usage:\n"
    "  psm_fem run CASE.yaml [--set key=value]... [--out DIR] [--verbose]\n"
    "      one FEM run of the case as written (plus overrides); results in DIR\n"
    "      (params.yaml, summary.json, field.csv, mesh.vtu, curve.csv); --verbose prints\n"
    "      every Newton iteration of an incremental (Mohr-Coulomb) run on stderr\n"
    "  mpirun -np N psm_fem run CASE.yaml ...\n"
    "      the same on N MPI ranks (elasticity; a failure model runs on one rank only)\n";

using Args = cli::CommandLine;

Args parse(int argc, char** argv) {
  Args a = cli::parse_command_line(argc, argv, false, true);
  if (a.command != "run" && a.command != "sweep")
    throw std::invalid_argument("unknown command '" + a.command + "'");
  if (a.command == "sweep" && reference_fem::mpi::launched())
    throw std::invalid_argument("sweep runs in one process: start it without mpirun");
  if (a.case_file.empty()) throw std::invalid_argument("missing CASE.yaml");
  return a;
}

/// Every variant of the case's sweeps (common/cases/sweep.h), a FemProblem each.
int sweep(const Args& a) {
  const cases::Registries none{}; // the FEM does not check the particle solver's names
  const auto one = [&](const std::vector<cases::Override>& all, const std::string& dir,
                       const std::string& variant_id, io::Summary& partial) {
    const cases::CaseSpec spec = cases::load_case(a.case_file, all, none);
    std::optional<reference_fem::FemProblem> problem;
    try {
      cli::run_into_folder(
          dir, spec.name,
          [&](const std::string& d) {
            problem.emplace(spec, d, variant_id);
            problem->set_verbose(a.verbose);
            problem->run();
          },
          [&] { return problem ? problem->summary() : io::Summary(); });
    } catch (...) {
      if (problem) partial = problem->summary();
      throw;
    }
    return problem->summary();
  };
  return cases::report_sweep(cases::run_sweep(a.case_file, a.overrides, none, a.out, true,
                                              "deal.II FEM", "psm_fem sweep", one),
                             a.out);
}

int run(const Args& a) {
  if (a.command == "sweep") return sweep(a);
  // The FEM does not use the particle solver's calibrations or force kernels: not checked.
  const cases::CaseSpec spec = cases::load_case(a.case_file, a.overrides, cases::Registries{});
  std::optional<reference_fem::FemProblem> problem;
  const auto one_run = [&](const std::string& dir) {
    problem.emplace(spec, dir);
    problem->set_verbose(a.verbose);
    if (reference_fem::mpi::launched()) problem->distribute();
    problem->run();
  };
  const auto summary = [&] { return problem ? problem->summary() : io::Summary(); };
  // Under mpirun rank 0 holds the folder's lock and every rank writes into its temporary folder.
  if (reference_fem::mpi::launched())
    reference_fem::mpi::run_into_folder(a.out, spec.name, one_run, summary);
  else
    cli::run_into_folder(a.out, spec.name, one_run, summary);
  if (reference_fem::mpi::rank() != 0) return 0;
  std::cout << spec.name << (a.out.empty() ? "" : " -> " + a.out) << "\n";
  for (const auto& [k, v] : problem->summary().entries())
    std::cout << "  " << k << ": " << io::Summary::format(v) << "\n";
  return 0;
}

} // namespace

int main(int argc, char** argv) {
  const reference_fem::mpi::Session mpi(
      argc, argv); // MPI now under mpirun, else only where CG + AMG runs
  std::ostringstream silent;
  std::streambuf* const cerr = std::cerr.rdbuf();
  if (reference_fem::mpi::rank() != 0) std::cerr.rdbuf(silent.rdbuf()); // rank 0 reports for all
  const int status =
      cli::run_command_line("psm_fem", kUsage, [&] { return run(parse(argc, argv)); });
  std::cerr.rdbuf(cerr);
  return status;
}
