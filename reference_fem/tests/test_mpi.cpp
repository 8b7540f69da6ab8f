// psm_fem on MPI ranks, run as a user would (mpirun -np N psm_fem run ...): the answer does not
// depend on the number of ranks (E2, nu2, the curve and field.csv of np = 1, 2 and 4, the last
// oversubscribed, equal the serial UMFPACK run within the solver tolerance), mesh.vtu holds the
// serial run's fields and each triangle's rank, failure models are refused on several ranks, and
// every rank exits with the same status (a failure on one rank included) while only rank 0 prints.
#include "reference_fem/tests/process_helpers.h"

#include <algorithm>
#include <filesystem>
#include <iostream>

#include <gtest/gtest.h>

namespace {

using namespace psm::reference_fem::testing;

const std::string kCases = PSM_CASES_DIR;

/// Runs psm_fem (on n ranks through mpirun, or without it for n = 0); stderr into err.
int run_fem(int n, const std::string& args, const std::string& err = "/dev/null") {
  const std::string launcher = n == 0 ? ""
                                      : std::string(PSM_MPIEXEC) + " " + PSM_MPIEXEC_FLAGS +
                                            " -np " + std::to_string(n) + " ";
  return exit_status("timeout 120 " + launcher + PSM_FEM_BINARY + " " + args + " > /dev/null 2> " +
                     err);
}

/// PSM_WORK_DIR/NAME, removed; PSM_WORK_DIR itself created (a test run alone, the first to
/// write there, wrote NAME.err into a folder that did not exist).
std::string fresh_dir(const std::string& name) {
  const std::string dir = std::string(PSM_WORK_DIR) + "/" + name;
  std::filesystem::create_directories(PSM_WORK_DIR);
  std::filesystem::remove_all(dir);
  return dir;
}

/// max |u_a - u_b| / max |u_a| over field.csv files of the same particles (checked: same x, y).
double field_difference(const std::string& a_dir, const std::string& b_dir) {
  const Field a = read_field(a_dir + "/field.csv"), b = read_field(b_dir + "/field.csv");
  EXPECT_FALSE(a.x.empty());
  EXPECT_EQ(a.x.size(), b.x.size());
  if (a.x.empty() || a.x.size() != b.x.size()) return 1.0;
  double umax = 0.0, dmax = 0.0;
  for (std::size_t i = 0; i < a.x.size(); ++i) {
    EXPECT_EQ(a.x[i], b.x[i]); // particle i is the same particle on any number of ranks
    EXPECT_EQ(a.y[i], b.y[i]);
    umax = std::max({umax, std::abs(a.ux[i]), std::abs(a.uy[i])});
    dmax = std::max({dmax, std::abs(a.ux[i] - b.ux[i]), std::abs(a.uy[i] - b.uy[i])});
  }
  return dmax / umax;
}

double relative(double a, double b) {
  return std::abs(a - b) / std::abs(b);
}

/// One case serial (direct), then on each number of ranks (CG + AMG): the same answer. The
/// serial run's results stay in PSM_WORK_DIR/NAME-serial.
void same_answer_on_any_number_of_ranks(const std::string& name, const std::string& sets,
                                        const std::vector<int>& ranks,
                                        const std::vector<std::string>& quantities,
                                        double tolerance) {
  const std::string args = "run " + kCases + "/" + name + ".yaml --set outputs.fields=true " + sets;
  const std::string serial = fresh_dir(name + "-serial");
  ASSERT_EQ(run_fem(0, args + " --set fem.linear_solver=direct --out " + serial), 0);
  const std::string s = read_text(serial + "/summary.json");
  for (int n : ranks) {
    const std::string dir = fresh_dir(name + "-np" + std::to_string(n));
    ASSERT_EQ(run_fem(n, args + " --set fem.linear_solver=cg-amg --out " + dir), 0) << n;
    const std::string p = read_text(dir + "/summary.json");
    // shall report the number of ranks it ran on
    EXPECT_EQ(summary_number(p, "n_ranks"), n);
    // shall give the serial run's answer within the solver tolerance (1e-12 relative residual)
    for (const std::string& q : quantities) {
      EXPECT_LE(relative(summary_number(p, q), summary_number(s, q)), tolerance) << q << " " << n;
      std::cout << name << " np = " << n << ": " << q << " relative difference "
                << relative(summary_number(p, q), summary_number(s, q)) << "\n";
    }
    const double du = field_difference(serial, dir);
    EXPECT_LE(du, tolerance) << n;
    std::cout << name << " np = " << n << ": max |du| / max |u| = " << du << "\n";
    // shall write the serial run's mesh.vtu fields (the stresses within the tolerance), and each
    // triangle's rank: every rank owns some, and no other value occurs
    const std::string vtu = read_text(dir + "/mesh.vtu"),
                      serial_vtu = read_text(serial + "/mesh.vtu");
    const std::vector<double> rank = vtu_array(vtu, "rank");
    ASSERT_EQ(static_cast<long>(rank.size()), static_cast<long>(summary_number(s, "n_triangles")));
    std::vector<int> owned(n, 0);
    for (double r : rank) {
      ASSERT_TRUE(r >= 0 && r < n && r == std::floor(r)) << r;
      ++owned[static_cast<int>(r)];
    }
    for (int r = 0; r < n; ++r)
      EXPECT_GT(owned[r], 0) << "rank " << r << " of " << n;
    std::vector<std::string> names = vtu_names(serial_vtu, "CellData"); // region, failed, ...
    names.insert(std::find(names.begin(), names.end(), "failed") + 1, "rank");
    EXPECT_EQ(vtu_names(vtu, "CellData"), names);
    EXPECT_EQ(vtu_names(vtu, "PointData"), vtu_names(serial_vtu, "PointData"));
    const std::vector<std::string> fields{"sxx", "syy", "sxy", "s1", "s2", "particle_syy"};
    double scale = 0.0; // the largest stress of any component (sxx is round-off in uniaxial y)
    for (const std::string& field : fields)
      for (double v : vtu_array(serial_vtu, field))
        scale = std::max(scale, std::abs(v));
    for (const std::string& field : fields) {
      const std::vector<double> a = vtu_array(vtu, field), b = vtu_array(serial_vtu, field);
      ASSERT_EQ(a.size(), b.size()) << field;
      double diff = 0.0;
      for (std::size_t i = 0; i < a.size(); ++i)
        diff = std::max(diff, std::abs(a[i] - b[i]));
      EXPECT_LE(diff, tolerance * scale) << field << " np = " << n;
    }
    EXPECT_EQ(vtu_array(vtu, "node_tag"), vtu_array(serial_vtu, "node_tag"));
  }
}

// With the curve of the top side: its internal forces, summed from every rank's share.
TEST(PsmFemMpi, FiveDistributionsSameAnswerOnOneTwoFourRanks) {
  same_answer_on_any_number_of_ranks(
      "five-distributions", "--set particles.distribution=mesh --set outputs.curve=top", {1, 2, 4},
      {"E2", "nu2", "peak_force", "elastic_stiffness"}, 1e-9);
  // shall give the serial (UMFPACK) answer to round-off with the direct solver on 2 ranks
  const std::string direct = fresh_dir("five-distributions-direct-np2");
  ASSERT_EQ(run_fem(2, "run " + kCases +
                           "/five-distributions.yaml --set particles.distribution=mesh --set "
                           "outputs.fields=true --set fem.linear_solver=direct --out " +
                           direct),
            0);
  EXPECT_LE(field_difference(std::string(PSM_WORK_DIR) + "/five-distributions-serial", direct),
            1e-12);
}

// Per-triangle materials: a wrong cell-to-triangle correspondence would change E2.
TEST(PsmFemMpi, StiffnessContrastSameAnswerOnFourRanks) {
  same_answer_on_any_number_of_ranks("hard-stiffness-contrast", "", {4}, {"E2", "nu2"}, 1e-8);
}

TEST(PsmFemMpi, FailureModelsRefusedOnTwoRanksRunOnOne) {
  const std::string err = fresh_dir("refused") + ".err";
  const std::string bar = "run " + kCases + "/tension-bar.yaml";
  // shall refuse Mohr-Coulomb and Rankine on 2 ranks: exit 2, one message naming the key
  for (const char* model : {"mohr-coulomb", "rankine"}) {
    EXPECT_EQ(run_fem(2, bar + " --set fem.failure_model=" + model, err), 2) << model;
    const std::string message = read_text(err);
    EXPECT_EQ(count_of(message, "psm_fem: "), 1) << message;
    EXPECT_NE(message.find("fem.failure_model = " + std::string(model)), std::string::npos);
    EXPECT_NE(message.find("2 ranks"), std::string::npos) << message;
  }
  // shall run a failure model on one rank (the serial code): the bar's peak sigma_t A = 75 kN
  const std::string out = fresh_dir("rankine-np1");
  ASSERT_EQ(run_fem(1, bar + " --set fem.failure_model=rankine --out " + out), 0);
  const std::string summary = read_text(out + "/summary.json");
  EXPECT_NEAR(summary_number(summary, "peak_force"), 75e3, 750.0);
  EXPECT_EQ(summary_number(summary, "n_ranks"), 1.0);
}

// A failure on rank 0 alone (field.csv cannot replace a directory) stops every rank, exit 1.
TEST(PsmFemMpi, AFailureOnOneRankStopsEveryRank) {
  const std::string err = fresh_dir("rank0-fails") + ".err";
  const std::string out = std::string(PSM_WORK_DIR) + "/rank0-fails";
  std::filesystem::create_directories(out + "/field.csv/in-the-way");
  EXPECT_EQ(
      run_fem(2,
              "run " + kCases + "/five-distributions.yaml --set outputs.fields=true --out " + out,
              err),
      1);
  const std::string message = read_text(err);
  // shall print one message (rank 0's) naming the file; no rank is left waiting (timeout 120 s)
  EXPECT_EQ(count_of(message, "psm_fem: "), 1) << message;
  EXPECT_NE(message.find("field.csv"), std::string::npos) << message;
}

} // namespace
