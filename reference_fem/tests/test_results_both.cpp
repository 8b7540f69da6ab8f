// Results a user can read, from both executables run as a user runs them (docs/results.md):
// stresses per triangle and per particle, reactions per constrained selector, the curve of a
// static run, the input mesh's node tags, all with the same names in both solvers.
#include "common/io/curve.h"
#include "reference_fem/tests/process_helpers.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
using psm::reference_fem::testing::read_text;
using psm::reference_fem::testing::summary_number;
using psm::reference_fem::testing::vtu_array;
using psm::reference_fem::testing::vtu_names;

const char* kSolvers[2] = {PSM_BINARY, PSM_FEM_BINARY};

fs::path scene_dir(const std::string& name) {
  const fs::path dir = fs::path(PSM_WORK_DIR) / ("results-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

int run(const std::string& binary, const std::string& args) {
  return psm::reference_fem::testing::exit_status(binary + " " + args + " > /dev/null 2>&1");
}

std::string header(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  return line;
}

// Requirement: a plate under a uniform traction sigma has, in both solvers, sxx = sigma in every
// triangle and at every particle (to 1e-12), syy = sxy = 0, szz = nu (sxx + syy) (plane strain),
// s1 = sigma; the reaction of the held side is -sigma H t and the reactions sum to minus the
// applied load; a static run with outputs.curve writes its one-point curve; field.csv,
// triangles.csv and mesh.vtu have the same columns (fields) in both solvers, the FEM's mesh.vtu
// with its `failed` cell field in addition.
TEST(BothSolvers, StressesReactionsAndCurveOfAStaticPlate) {
  const fs::path dir = scene_dir("plate");
  const double sigma = 2e6, h = 0.01, nu = 0.23;
  std::ofstream(dir / "plate.yaml")
      << "case: plate\ngeometry: {width: 0.02, height: 0.01}\nparticles: {spacing: 0.004}\n"
         "boundary_conditions:\n  - {on: left, ux: 0}\n  - {on: bottom-left, uy: 0}\n"
         "loads:\n  - {on: right, traction: [2.0e6, 0]}\noutputs: {curve: right}\n";
  std::string headers[2][2];
  for (int k = 0; k < 2; ++k) {
    const fs::path out = dir / (k == 0 ? "psm" : "fem");
    ASSERT_EQ(run(kSolvers[k], "run " + (dir / "plate.yaml").string() + " --out " + out.string()),
              0);
    for (const char* file : {"triangles.csv", "field.csv"}) {
      const psm::io::Table t = psm::io::read_table((out / file).string());
      ASSERT_FALSE(t.rows.empty()) << file;
      for (const auto& r : t.rows) {
        const double sxx = r[t.column("sxx")], syy = r[t.column("syy")];
        EXPECT_NEAR(sxx, sigma, 1e-12 * sigma) << out << "/" << file;
        EXPECT_NEAR(syy, 0.0, 1e-12 * sigma) << file;
        EXPECT_NEAR(r[t.column("sxy")], 0.0, 1e-12 * sigma) << file;
        EXPECT_NEAR(r[t.column("szz")], nu * (sxx + syy), 1e-12 * sigma) << file;
        EXPECT_NEAR(r[t.column("s1")], sigma, 1e-12 * sigma) << file;
        EXPECT_NEAR(r[t.column("s2")], 0.0, 1e-12 * sigma) << file;
      }
    }
    headers[k][0] = header(out / "field.csv");
    headers[k][1] = header(out / "triangles.csv");
    const std::string vtu = read_text((out / "mesh.vtu").string());
    const std::vector<std::string> point = vtu_names(vtu, "PointData");
    EXPECT_EQ(point, (std::vector<std::string>{"displacement", "node_tag", "particle_sxx",
                                               "particle_syy", "particle_sxy", "particle_szz",
                                               "particle_s1", "particle_s2"}))
        << out;
    std::vector<std::string> cell{"region", "sxx", "syy", "sxy", "szz", "s1", "s2"};
    if (k == 1) cell.insert(cell.begin() + 1, "failed");
    EXPECT_EQ(vtu_names(vtu, "CellData"), cell) << out;
    const std::vector<double> cell_sxx = vtu_array(vtu, "sxx");
    EXPECT_EQ(cell_sxx.size(), psm::io::read_table((out / "triangles.csv").string()).rows.size());
    for (double v : cell_sxx)
      EXPECT_NEAR(v, sigma, 1e-12 * sigma) << out;
    for (double v : vtu_array(vtu, "particle_sxx"))
      EXPECT_NEAR(v, sigma, 1e-12 * sigma) << out;
    const std::string json = read_text((out / "summary.json").string());
    const double rx = summary_number(json, "reaction_left_x"),
                 ry = summary_number(json, "reaction_bottom-left_y");
    EXPECT_NEAR(rx, -sigma * h, 1e-9 * sigma * h) << out; // the support holds the load
    EXPECT_NEAR(ry, 0.0, 1e-9 * sigma * h) << out;
    EXPECT_NEAR(rx + sigma * h, 0.0, 1e-9 * sigma * h); // reactions + loads = 0
    const psm::io::Table c = psm::io::read_table((out / "curve.csv").string());
    ASSERT_EQ(c.rows.size(), 1u) << out;
    EXPECT_NEAR(c.rows[0][c.column("force")], sigma * h, 1e-9 * sigma * h);
    EXPECT_EQ(c.rows[0][c.column("reaction_left_x")], rx); // the summary's, as a column
    EXPECT_NEAR(summary_number(json, "peak_force"), sigma * h, 1e-9 * sigma * h);
  }
  EXPECT_EQ(headers[0][0], headers[1][0]);
  EXPECT_EQ(headers[0][1], headers[1][1]);
  EXPECT_EQ(headers[0][0], "particle,x,y,ux,uy,node_tag,sxx,syy,sxy,szz,s1,s2");
}

// Requirement: field.csv and mesh.vtu carry the Gmsh file's node tags (both solvers renumber),
// mesh.vtu's exactly (a tag of eight digits, written at full precision); a Gmsh run reports no
// spacing; plane stress gives szz = 0.
TEST(BothSolvers, FieldCarriesGmshNodeTags) {
  const fs::path dir = scene_dir("tags");
  std::ofstream(dir / "square.msh")
      << "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n"
         "40 0 0 0\n17 1 0 0\n12345678 1 1 0\n5 0 1 0\n$EndNodes\n$Elements\n2\n"
         "1 2 0 40 17 12345678\n2 2 0 40 12345678 5\n$EndElements\n";
  std::ofstream(dir / "square.yaml")
      << "case: square\ngeometry: {type: gmsh, mesh_file: square.msh}\n"
         "material: {plane_state: plane-stress}\n"
         "boundary_conditions:\n  - {on: left, ux: 0}\n  - {on: bottom-left, uy: 0}\n"
         "loads:\n  - {on: right, traction: [1.0e6, 0]}\n";
  for (int k = 0; k < 2; ++k) {
    const fs::path out = dir / (k == 0 ? "psm" : "fem");
    ASSERT_EQ(run(kSolvers[k], "run " + (dir / "square.yaml").string() + " --out " + out.string()),
              0);
    const psm::io::Table t = psm::io::read_table((out / "field.csv").string());
    ASSERT_EQ(t.rows.size(), 4u);
    const std::vector<double> vtu_tags =
        vtu_array(read_text((out / "mesh.vtu").string()), "node_tag");
    ASSERT_EQ(vtu_tags.size(), 4u) << out;
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
      const std::vector<double>& r = t.rows[i];
      const double x = r[t.column("x")], y = r[t.column("y")];
      const double tag = x == 0 ? (y == 0 ? 40 : 5) : (y == 0 ? 17 : 12345678);
      EXPECT_EQ(r[t.column("node_tag")], tag) << out << " at " << x << ", " << y;
      EXPECT_EQ(vtu_tags[i], tag) << out << " at " << x << ", " << y; // particle order
      EXPECT_EQ(r[t.column("szz")], 0.0);
      EXPECT_NEAR(r[t.column("sxx")], 1e6, 1e-6);
    }
    const std::string json = read_text((out / "summary.json").string());
    EXPECT_EQ(json.find("\"spacing\""), std::string::npos) << out;
  }
}

// Requirement: a displacement-controlled run reports the reactions of every constrained
// selector, in its summary and as curve columns at every point; the FEM's static solve balances
// them (sum 0), and the pulled side's reaction is the curve's force at every point (both drivers
// of the particle solver, the FEM).
TEST(BothSolvers, ReactionsOfADisplacementControlledRun) {
  const fs::path dir = scene_dir("pull");
  std::ofstream(dir / "pull.yaml")
      << "case: pull\ngeometry: {width: 0.02, height: 0.01}\nparticles: {spacing: 0.005}\n"
         "material: {plane_state: plane-stress}\n"
         "boundary_conditions:\n  - {on: left, ux: 0}\n  - {on: bottom-left, uy: 0}\n"
         "  - {on: right, vx: 0.01}\nloading: {duration: 1.0e-4}\n"
         "outputs: {curve: right, curve_points: 5}\n";
  const std::string event_driven = " --set model.features=failure --set solver.method=event-driven";
  for (int k = 0; k < 3; ++k) {
    const fs::path out = dir / (k == 0 ? "psm" : k == 1 ? "fem" : "psm-event-driven");
    ASSERT_EQ(run(kSolvers[k % 2], "run " + (dir / "pull.yaml").string() + " --out " +
                                       out.string() + (k == 2 ? event_driven : "")),
              0)
        << out;
    const std::string json = read_text((out / "summary.json").string());
    const double left = summary_number(json, "reaction_left_x"),
                 right = summary_number(json, "reaction_right_x");
    ASSERT_TRUE(std::isfinite(left) && std::isfinite(right)) << json;
    const psm::io::Table c = psm::io::read_table((out / "curve.csv").string());
    ASSERT_GE(c.rows.size(), 1u);
    EXPECT_NEAR(right, c.rows.back()[c.column("force")], 1e-9 * std::abs(right)) << out;
    for (const auto& row : c.rows) // the curve side is pulled in +x: its reaction is the force
      EXPECT_NEAR(row[c.column("reaction_right_x")], row[c.column("force")], 1e-9 * std::abs(right))
          << out;
    if (k >= 1) { // static solves: the supports balance, F = E (u / L) H t = 19 kN
      for (const auto& row : c.rows)
        EXPECT_NEAR(row[c.column("reaction_left_x")], -row[c.column("force")], 1e-9 * right);
      EXPECT_NEAR(left + right, 0.0, 1e-9 * right);
      EXPECT_NEAR(right, 38e9 * (1e-6 / 0.02) * 0.01, 1e-9 * right);
    }
  }
}

// Requirement: psm_fem --verbose shall print every Newton iteration of a Mohr-Coulomb run on
// stderr (its residual against the tolerance's scale) and nothing without it; psm shall refuse
// the option it does not have (exit 2, naming it). (Replaces a PSM_FEM_DEBUG variable read
// inside the Newton loop.)
TEST(PsmFemCli, VerbosePrintsTheNewtonIterations) {
  const fs::path dir = scene_dir("verbose");
  const std::string args = "run " + std::string(PSM_CASES_DIR) +
                           "/ucs-compression.yaml --set sweeps=[] --set particles.spacing=0.01 "
                           "--set loading.increments=4";
  const auto stderr_of = [&](const std::string& binary, const std::string& extra,
                             const std::string& name) {
    const fs::path err = dir / (name + ".err");
    const int status = psm::reference_fem::testing::exit_status(binary + " " + args + " --out " +
                                                                (dir / name).string() + extra +
                                                                " > /dev/null 2> " + err.string());
    return std::make_pair(status, read_text(err.string()));
  };
  const auto [quiet_status, quiet] = stderr_of(PSM_FEM_BINARY, "", "quiet");
  const auto [verbose_status, verbose] = stderr_of(PSM_FEM_BINARY, " --verbose", "verbose");
  ASSERT_EQ(quiet_status, 0) << quiet;
  ASSERT_EQ(verbose_status, 0) << verbose;
  EXPECT_EQ(quiet.find("newton"), std::string::npos) << quiet;
  const double iterations =
      summary_number(read_text((dir / "verbose" / "summary.json").string()), "newton_iterations");
  EXPECT_GT(iterations, 0);
  EXPECT_EQ(psm::reference_fem::testing::count_of(verbose, "psm_fem: newton t "),
            static_cast<int>(iterations))
      << verbose;
  const auto [psm_status, psm_err] = stderr_of(PSM_BINARY, " --verbose", "psm");
  EXPECT_EQ(psm_status, 2);
  EXPECT_NE(psm_err.find("unknown option --verbose"), std::string::npos) << psm_err;
}

} // namespace
