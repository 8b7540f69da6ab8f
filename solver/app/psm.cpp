// psm: the particle-spring solver's command line.
//   psm run CASE.yaml [--set key=value]... [--out DIR] [--threads N]
//   psm sweep CASE.yaml [--set key=value]... [--out DIR] [--threads N]
//   psm mesh CASE.yaml [--set key=value]... [--out FILE.vtu]
//   psm describe
// Exit status: 0 success, 1 a run failed (solver, stability guard), 2 bad input or usage.
#include "common/cases/scene.h"
#include "common/cases/sweep.h"
#include "common/cli/cli.h"
#include "common/mesh/distributions.h"
#include "common/mesh/io.h"
#include "solver/drivers/run_case.h"
#include "solver/model/calibration.h"

#include <cstring>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include <omp.h>

namespace {

using namespace psm;

constexpr const char* kUsage =
    "usage:\n"
    "  psm run CASE.yaml [--set key=value]... [--out DIR] [--threads N]\n"
    "      one run of the case as written (plus overrides); results in DIR\n"
    "  psm sweep CASE.yaml [--set key=value]... [--out DIR] [--threads N]\n"
    "      every variant of the case's sweeps, DIR/<variant>/ each, DIR/table.{csv,md}\n"
    "  psm mesh CASE.yaml [--set key=value]... [--out FILE.vtu]\n"
    "      the case's particles and triangles, their quality, optionally as VTU\n"
    "  psm describe\n"
    "      every case-file key with its type, default, range and help\n";

using Args = cli::CommandLine;

Args parse(int argc, char** argv) {
  Args a = cli::parse_command_line(argc, argv, true);
  if (a.command != "describe" && a.case_file.empty())
    throw std::invalid_argument("missing CASE.yaml");
  return a;
}

void print_summary(const io::Summary& s) {
  for (const auto& [k, v] : s.entries())
    std::cout << "  " << k << ": " << io::Summary::format(v) << "\n";
}

int run(const Args& a) {
  if (a.threads > 0) omp_set_num_threads(a.threads);
  if (a.command == "describe") {
    std::cout << cases::describe_schema(solver::solver_registries())
              << "\nCalibrations (model.calibration):\n";
    for (const solver::CalibrationInfo& c : solver::calibration_registry())
      std::cout << "  " << c.name << ": " << c.help << "\n";
    std::cout << "\nDistributions (particles.distribution):\n";
    for (const mesh::DistributionInfo& d : mesh::distribution_registry())
      std::cout << "  " << d.name << " (" << d.label << "): " << d.help << "\n";
    return 0;
  }
  if (a.command == "run") {
    const cases::CaseSpec spec =
        cases::load_case(a.case_file, a.overrides, solver::solver_registries());
    std::optional<solver::CaseRun> r;
    cli::run_into_folder(
        a.out, spec.name, [&](const std::string& dir) { r.emplace(spec, dir), r->run(); },
        [&] { return r ? r->summary() : io::Summary(); });
    std::cout << spec.name << (a.out.empty() ? "" : " -> " + a.out) << "\n";
    print_summary(r->summary());
    return 0;
  }
  if (a.command == "sweep") {
    return cases::report_sweep(solver::run_sweep(a.case_file, a.overrides, a.out, true), a.out);
  }
  if (a.command == "mesh") {
    const cases::CaseSpec spec =
        cases::load_case(a.case_file, a.overrides, solver::solver_registries());
    const mesh::Mesh m = cases::build_mesh(spec);
    std::cout << m.origin << ": " << mesh::to_string(mesh::quality(m)) << "\n";
    if (!a.out.empty()) mesh::write_vtu(a.out, m, {}, {});
    return 0;
  }
  throw std::invalid_argument("unknown command '" + a.command + "'");
}

} // namespace

int main(int argc, char** argv) {
  return psm::cli::run_command_line("psm", kUsage, [&] { return run(parse(argc, argv)); });
}
