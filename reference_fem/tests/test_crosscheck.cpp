// The cross-check: the particle solver (psm, exact calibration) and the FEM reference (psm_fem)
// on the same case files give the same displacements: the same mesh gives the same stiffness.
// Both executables are run as a user would run them; their field.csv files are compared.
#include "reference_fem/tests/process_helpers.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <vector>

#include <gtest/gtest.h>

namespace {

using psm::reference_fem::testing::Field;
using psm::reference_fem::testing::read_field;

int run(const std::string& binary, const std::string& args) {
  return psm::reference_fem::testing::exit_status(binary + " " + args + " > /dev/null 2>&1");
}

double compare(const std::string& name, const std::string& sets, const std::string& tag) {
  const std::string dir = std::string(PSM_WORK_DIR) + "/" + name + "-" + tag;
  std::filesystem::remove_all(dir);
  const std::string common_args =
      "run " + std::string(PSM_CASES_DIR) + "/" + name + ".yaml --set outputs.fields=true " + sets;
  EXPECT_EQ(run(PSM_BINARY, common_args + " --out " + dir + "/psm"), 0) << name << " " << tag;
  EXPECT_EQ(run(PSM_FEM_BINARY, common_args + " --out " + dir + "/fem"), 0) << name << " " << tag;
  const Field a = read_field(dir + "/psm/field.csv"), b = read_field(dir + "/fem/field.csv");
  EXPECT_EQ(a.x.size(), b.x.size());
  if (a.x.empty() || a.x.size() != b.x.size()) return 1.0;
  double umax = 0.0, dmax = 0.0;
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    EXPECT_EQ(a.x[i], b.x[i]); // the same particles in the same order
    EXPECT_EQ(a.y[i], b.y[i]);
    umax = std::max({umax, std::abs(b.ux[i]), std::abs(b.uy[i])});
    dmax = std::max({dmax, std::abs(a.ux[i] - b.ux[i]), std::abs(a.uy[i] - b.uy[i])});
  }
  return dmax / umax;
}

TEST(CrossCheck, ElasticBlockParticleSpringEqualsFem) {
  const double d = compare("elastic-block", "--set model.calibration=exact", "exact");
  // shall give the FEM displacements with the exact calibration: max |du| / max |u| <= 1e-8
  EXPECT_LE(d, 1e-8);
  std::cout << "elastic-block: max |u_psm - u_fem| / max |u_fem| = " << d << "\n";
}

TEST(CrossCheck, FiveDistributionsParticleSpringEqualsFem) {
  for (const char* dist : {"hex", "grid", "mesh", "packed", "jitter"}) {
    const double d = compare(
        "five-distributions",
        std::string("--set model.calibration=exact --set particles.distribution=") + dist, dist);
    // shall give the FEM displacements with the exact calibration: max |du| / max |u| <= 1e-8
    EXPECT_LE(d, 1e-8) << dist;
    std::cout << "five-distributions " << dist << ": max |u_psm - u_fem| / max |u_fem| = " << d
              << "\n";
  }
}

int exit_code(const std::string& args) {
  return run(PSM_FEM_BINARY, args);
}

TEST(PsmFemCli, ExitCodes) {
  const std::string ucs = std::string(PSM_CASES_DIR) + "/ucs-compression.yaml";
  // shall exit with 2 on bad input: an invalid key value, a missing case file, a bad option
  EXPECT_EQ(exit_code("run " + ucs + " --set fem.linear_solver=gmres"), 2);
  EXPECT_EQ(exit_code("run /nonexistent/case.yaml"), 2);
  EXPECT_EQ(exit_code("run " + ucs + " --bogus"), 2);
  EXPECT_EQ(exit_code("run"), 2);
  // shall exit with 1 when the run fails: Newton with one iteration and no cutback past yield
  EXPECT_EQ(exit_code("run " + ucs +
                      " --set particles.spacing=0.01 --set "
                      "fem.max_newton_iterations=1 --set fem.max_cutbacks=0"),
            1);
  // shall exit with 0 on success
  EXPECT_EQ(exit_code("run " + ucs + " --set particles.spacing=0.01 --set loading.increments=10"),
            0);
}

// The FEM on the new scenes: the same displacements as the particle solver on the quarter ring
// (a domain with arcs, a pressure) and the cantilever (a point force); bad scenes exit 2.
TEST(CrossCheck, NewScenesParticleSpringEqualsFem) {
  for (const char* name : {"lame-ring", "cantilever-tip-load"}) {
    const double d = compare(name, "--set particles.spacing=0.005", name);
    EXPECT_LE(d, 1e-8) << name;
  }
}

TEST(PsmFemCli, SceneErrorsExit2) {
  const std::string five = std::string(PSM_CASES_DIR) + "/five-distributions.yaml";
  EXPECT_EQ(exit_code("run " + five + " --set material.youngs_modulus=1e308"), 2);
  EXPECT_EQ(exit_code("run " + five + " --set boundary_conditions.1.uy=0.001"), 2);
  // A loaded piece without support: before, UMFPACK "solved" it (u = 1.7e10 m, status ok).
  const std::filesystem::path dir = std::filesystem::path(PSM_WORK_DIR) / "pieces";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "two.msh")
      << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n8\n1 0 0 0\n2 1 0 0\n3 1 1 0\n"
         "4 0 1 0\n5 2 0 0\n6 3 0 0\n7 3 1 0\n8 2 1 0\n$EndNodes\n$Elements\n4\n"
         "1 2 0 1 2 3\n2 2 0 1 3 4\n3 2 0 5 6 7\n4 2 0 5 7 8\n$EndElements\n";
  std::ofstream(dir / "two.yaml")
      << "case: two\ngeometry: {type: gmsh, mesh_file: two.msh}\nboundary_conditions:\n"
         "  - {on: left, ux: 0, uy: 0}\nloads:\n  - {on: right, traction: [1.0e6, 0]}\n";
  EXPECT_EQ(exit_code("run " + (dir / "two.yaml").string()), 2);
  // --out that is a file
  std::ofstream(dir / "a-file") << "x";
  EXPECT_EQ(exit_code("run " + five + " --out " + (dir / "a-file").string()), 2);
}

} // namespace

namespace {

/// The value of `column` in each data row of a sweep's table.csv (plain CSV, no quoting).
std::vector<std::string> table_column(const std::string& path, const std::string& column) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header, out;
  for (std::stringstream h(line); std::getline(h, line, ',');)
    header.push_back(line);
  const auto at = std::find(header.begin(), header.end(), column) - header.begin();
  for (std::string row; std::getline(in, row);) {
    std::vector<std::string> cells;
    for (std::stringstream r(row); std::getline(r, line, ',');)
      cells.push_back(line);
    out.push_back(at < static_cast<long>(cells.size()) ? cells[at] : "");
  }
  return out;
}

// `psm_fem sweep` shall run every variant of a case's sweeps into the folders `psm sweep` uses,
// with the same table, and (P1 = the exact calibration) the same energy errors; a bad override
// shall exit 2 before any run
TEST(CrossCheck, FemSweepIsPsmSweep) {
  const std::string dir = std::string(PSM_WORK_DIR) + "/sweep";
  std::filesystem::remove_all(dir);
  const std::string args = "sweep " + std::string(PSM_CASES_DIR) +
                           "/manufactured-disc.yaml --set model.calibration=exact";
  ASSERT_EQ(run(PSM_BINARY, args + " --out " + dir + "/psm"), 0);
  ASSERT_EQ(run(PSM_FEM_BINARY, args + " --out " + dir + "/fem"), 0);
  const std::vector<std::string> variants = table_column(dir + "/fem/table.csv", "variant");
  EXPECT_EQ(variants, table_column(dir + "/psm/table.csv", "variant"));
  ASSERT_EQ(variants.size(), 4u); // the case's four spacings
  for (const char* folder : {"spacing-0.02", "spacing-0.01", "spacing-0.005", "spacing-0.0025"}) {
    EXPECT_TRUE(std::filesystem::exists(dir + "/fem/" + folder + "/summary.json")) << folder;
    EXPECT_TRUE(std::filesystem::exists(dir + "/psm/" + folder + "/summary.json")) << folder;
  }
  const std::vector<std::string> a = table_column(dir + "/psm/table.csv", "energy_error");
  const std::vector<std::string> b = table_column(dir + "/fem/table.csv", "energy_error");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i)
    EXPECT_NEAR(std::stod(a[i]), std::stod(b[i]), 2e-5 * std::stod(b[i])) << variants[i];
  EXPECT_NE(psm::reference_fem::testing::read_text(dir + "/fem/table.md").find("(deal.II FEM)"),
            std::string::npos);
  EXPECT_EQ(run(PSM_FEM_BINARY, args + " --set particles.spacing=-1 --out " + dir + "/bad"), 2);
  EXPECT_FALSE(std::filesystem::exists(dir + "/bad/table.csv"));
}

} // namespace
