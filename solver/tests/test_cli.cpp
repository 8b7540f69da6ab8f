// The psm program as a user runs it: bad input exits 2 with a message naming the file, the key,
// the value and the valid range; output folders are complete, failed, or refused (a second
// concurrent run); a failed rerun never leaves an old ok summary.
#include "common/io/run_folder.h"
#include "common/tests/temp_dir.h"

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <sys/wait.h>

namespace {

namespace fs = std::filesystem;
using psm::testing::TempDir;

struct Result {
  int code = -1;
  std::string output; ///< stdout and stderr
};

Result psm(const std::string& args) {
  const std::string cmd = std::string(PSM_BINARY) + " " + args + " 2>&1";
  Result r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  std::array<char, 4096> buf;
  while (std::fgets(buf.data(), buf.size(), pipe))
    r.output += buf.data();
  const int status = ::pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

const std::string kFive = std::string(PSM_CASES_DIR) + "/five-distributions.yaml";
const std::string kSmall = " --set particles.spacing=0.02";

void expect_exit(const std::string& args, int code, std::initializer_list<std::string> parts) {
  const Result r = psm(args);
  EXPECT_EQ(r.code, code) << args << "\n" << r.output;
  for (const std::string& p : parts)
    EXPECT_NE(r.output.find(p), std::string::npos) << "'" << p << "' not in: " << r.output;
}

// Requirement: values that overflow double precision, a nearly incompressible plane-strain
// material and a static solve of a displacement-controlled scene are bad input (exit 2).
TEST(PsmCli, BadValuesExit2) {
  expect_exit("run " + kFive + " --set material.youngs_modulus=1e308", 2,
              {"five-distributions.yaml", "material.youngs_modulus = 1e308", "in (0, 1.0e+15]"});
  expect_exit("run " + kFive + " --set loads.0.traction=[0,-1e308]", 2,
              {"loads.0.traction.1 = -1e308", "in [-1.0e+15, 1.0e+15]"});
  expect_exit("run " + kFive + " --set material.poissons_ratio=0.4999999999", 2,
              {"material.poissons_ratio = 0.4999999999", "-1 < nu <= 0.4999"});
  expect_exit("run " + kFive +
                  " --set solver.method=static --set boundary_conditions.1.vy=1"
                  " --set loading.duration=1",
              2, {"solver.method = static", "vx or vy"});
  expect_exit(
      "run " + kFive + " --set boundary_conditions.1.uy=0.001", 2,
      {"boundary_conditions.1 = uy = 0.001", "conflicts with boundary_conditions.0 (uy = 0)"});
}

// Requirement: a run beyond the memory limit and a sweep of too many variants are refused
// before anything is made.
TEST(PsmCli, MemoryAndSweepLimits) {
  expect_exit("run " + kFive + " --set particles.spacing=3e-5", 2,
              {"particles.spacing = 3.0e-05", "GB of memory", "solver.memory_limit"});
  TempDir dir("cli_sweep");
  std::string values = "[";
  for (int i = 0; i < 1000; ++i) {
    if (i) values += ",";
    values += std::to_string(i);
  }
  values += "]";
  const std::string c =
      dir.write("many.yaml",
                "case: many\ngeometry: {width: 0.1, height: 0.1}\nboundary_conditions:\n"
                "  - {on: bottom, ux: 0, uy: 0}\nsweeps:\n  - {particles.seed: " +
                    values + ", solver.threads: " + values +
                    ", outputs.curve_points: " + values.substr(0, values.size() - 1) + ",1000]}\n");
  expect_exit("sweep " + c, 2, {"many.yaml", "sweeps = 1.001e+09 variants", "at most 10000 ("});
}

// Requirement: table.md after --set names the overrides in its "Produced by" line and shows the
// overridden material and its expected values (E2_exact, nu2_exact of Eq. 17).
TEST(PsmCli, SweepTableShowsOverrides) {
  TempDir dir("cli_table");
  const fs::path out = dir.path / "five";
  const Result r = psm("sweep " + kFive + kSmall +
                       " --set material.poissons_ratio=0.3 --set sweeps=[] --out " + out.string());
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string md = read(out / "table.md");
  EXPECT_NE(md.find("--set particles.spacing=0.02 --set material.poissons_ratio=0.3"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Material (after the overrides): E = 3.8e+10 Pa, nu = 0.3, plane-strain"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("nu2_exact"), std::string::npos) << md;
  // plane strain: nu2 = nu / (1 - nu) = 0.428571 (Eq. 17), E2 = E / (1 - nu^2) = 4.17582e10
  EXPECT_NE(md.find("| 0.428571 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 4.176e+10 |"), std::string::npos) << md;
}

// Requirement: loading.stop_after_drop says what its value means.
TEST(PsmCli, StopAfterDropHelpSaysWhat) {
  const Result r = psm("describe");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.output.find("0.3: stop when the force falls below 30 % of the peak"),
            std::string::npos);
}

// Requirement: --out is checked before the run: not a directory, or not writable, exits 2.
TEST(PsmCli, OutputFolderChecked) {
  TempDir dir("cli_out");
  const std::string file = dir.write("a-file", "x");
  expect_exit("run " + kFive + kSmall + " --out " + file, 2,
              {"--out", "exists and is not a directory"});
  expect_exit("run " + kFive + kSmall + " --out /proc/psm-out", 2, {"--out /proc/psm-out"});
  expect_exit("sweep " + kFive + kSmall + " --out " + file, 2,
              {"--out", "exists and is not a directory"});
  // A second run into a folder that another run holds is refused.
  {
    psm::io::FolderLock lock((dir.path / "busy").string());
    expect_exit("run " + kFive + kSmall + " --out " + (dir.path / "busy").string(), 2,
                {"another run is writing into this folder"});
  }
}

// Requirement: a rerun into an existing folder replaces its results (a harness's log.txt
// stays); a failed rerun leaves a summary that says failed and none of the old results.
TEST(PsmCli, OutputFolderCompleteOrFailed) {
  TempDir dir("cli_folder");
  const fs::path out = dir.path / "run";
  ASSERT_EQ(psm("run " + kFive + kSmall + " --set outputs.fields=true --out " + out.string()).code,
            0);
  EXPECT_NE(read(out / "summary.json").find("\"status\": \"ok\""), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "field.csv"));
  std::ofstream(out / "log.txt") << "the harness's log\n";
  ASSERT_EQ(psm("run " + kFive + kSmall + " --set outputs.fields=false --out " + out.string()).code,
            0);
  EXPECT_FALSE(fs::exists(out / "field.csv")); // stale: removed
  EXPECT_TRUE(fs::exists(out / "log.txt"));
  const Result failed = psm("run " + kFive + kSmall +
                            " --set solver.method=explicit --set solver.explicit.max_steps=10 "
                            "--set solver.explicit.check_interval=5 --out " +
                            out.string());
  EXPECT_EQ(failed.code, 1) << failed.output;
  const std::string summary = read(out / "summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("did not reach equilibrium"), std::string::npos) << summary;
  EXPECT_FALSE(fs::exists(out / "params.yaml"));
  for (const auto& entry : fs::directory_iterator(dir.path))
    EXPECT_EQ(entry.path().string().find(".tmp-"), std::string::npos) << entry.path();
}

// Requirement: a mesh of two pieces, one without support, is bad input naming the piece.
TEST(PsmCli, PieceWithoutSupport) {
  TempDir dir("cli_pieces");
  dir.write("two.msh", "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n8\n1 0 0 0\n2 1 0 0\n"
                       "3 1 1 0\n4 0 1 0\n5 2 0 0\n6 3 0 0\n7 3 1 0\n8 2 1 0\n$EndNodes\n"
                       "$Elements\n4\n1 2 0 1 2 3\n2 2 0 1 3 4\n3 2 0 5 6 7\n4 2 0 5 7 8\n"
                       "$EndElements\n");
  const std::string c =
      dir.write("two.yaml", "case: two\ngeometry: {type: gmsh, mesh_file: two.msh}\n"
                            "boundary_conditions:\n  - {on: left, ux: 0, uy: 0}\nloads:\n"
                            "  - {on: right, traction: [1.0e6, 0]}\n");
  expect_exit("run " + c, 2,
              {"two.yaml", "boundary_conditions", "the piece of 4 particles", "holds particle"});
}

} // namespace

namespace {
// Requirement: `psm describe` shall list the valid names of every registry-backed key (the
// calibrations and the force kernels), not a placeholder. (Regression: describe printed the
// schema without the solver's registries, so solver.force_kernel read "a name of the solver's
// calibration registry".)
TEST(PsmCli, DescribeListsTheRegistriesNames) {
  const Result r = psm("describe");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* row : {"| `solver.force_kernel` | name | `auto` | auto, element, springs, cst |",
                          "| `model.calibration` | name | `exact` | exact, paper, paper-fit8, dem"})
    EXPECT_NE(r.output.find(row), std::string::npos) << row;
  EXPECT_EQ(r.output.find("a name of the solver's"), std::string::npos);
}
} // namespace
