// The LAMMPS adapter's network, checked by hand on two triangles (docs/solver-contract.md), its
// refusals, and psm_lammps's exit codes.
#include "adapters/lammps/src/network.h"
#include "adapters/lammps/src/run_lammps.h"
#include "common/cases/case_spec.h"
#include "solver/drivers/run_case.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <unistd.h>

namespace {

using namespace psm;
namespace fs = std::filesystem;

// 1 m x 1 m, t = 0.5 m, plane stress E = 1 GPa, nu = 0.25; bottom held in y, bottom-left in x,
// the right side moved by ux = 1 mm, 1 MPa compression on top.
const char* kCase = R"(case: two-triangles
description: two triangles
expected: by hand
geometry: {type: rectangle, width: 1.0, height: 1.0, thickness: 0.5}
particles: {distribution: grid, spacing: 1.0}
material: {youngs_modulus: 1.0e9, poissons_ratio: 0.25, plane_state: plane-stress}
model: {calibration: dem-normal, features: elastic}
boundary_conditions:
  - {on: bottom, uy: 0}
  - {on: bottom-left, ux: 0}
  - {on: right, ux: 1.0e-3}
loads:
  - {on: top, traction: [0, -1.0e6]}
outputs: {fields: false}
)";

cases::CaseSpec two_triangle_case(const std::vector<cases::Override>& set = {}) {
  return cases::load_case_from_string(kCase, "two-triangles.yaml", set,
                                      solver::solver_registries());
}

/// Nodes 0 (0,0), 1 (1,0), 2 (1,1), 3 (0,1); triangles 0-1-2 and 0-2-3 (the diagonal 0-2).
mesh::Mesh two_triangles() {
  mesh::Mesh m;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.region = {0, 0};
  m.node_tag = {0, 1, 2, 3};
  return m;
}

std::vector<std::string> section(const std::string& text, const std::string& head) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line) && line.rfind(head, 0) != 0) {
  }
  std::getline(in, line); // the blank line after the heading
  std::vector<std::string> rows;
  while (std::getline(in, line) && !line.empty())
    rows.push_back(line);
  return rows;
}

std::vector<double> numbers(const std::string& row) {
  std::istringstream s(row);
  std::vector<double> v;
  for (double x; s >> x;)
    v.push_back(x);
  return v;
}

// By hand (docs/solver-contract.md): dem-normal kn_i = E2 t / (1 - nu2) l_i / d_i per triangle,
// E2 = E, nu2 = nu in plane stress: E t / (1 - nu) = 1e9 * 0.5 / 0.75 = 6.6667e8 N/m. A side:
// midpoint to centroid l = sqrt(5)/6, d = 1, one triangle: k = 6.6667e8 sqrt(5)/6 = 2.4845e8.
// The diagonal: l = sqrt(2)/6, d = sqrt(2), two triangles: k = 2 * 6.6667e8 / 6 = 2.2222e8.
// LAMMPS harmonic: E = K (r - r0)^2, K = k / 2.
TEST(LammpsNetwork, TwoTrianglesByHand) {
  const lammps::Network net = lammps::build_network(two_triangle_case(), two_triangles());
  const double unit = 1e9 * 0.5 / 0.75;
  const double k_side = unit * std::sqrt(5.0) / 6.0, k_diag = 2.0 * unit / 6.0;
  ASSERT_EQ(net.bonds.size(), 5u);
  for (const lammps::Bond& b : net.bonds) {
    const bool diagonal = b.a == 0 && b.b == 2;
    EXPECT_NEAR(b.k, diagonal ? k_diag : k_side, 1e-9 * k_side) << b.a << "-" << b.b;
    EXPECT_NEAR(b.r0, diagonal ? std::sqrt(2.0) : 1.0, 1e-15);
  }
  const std::string data = lammps::data_file(net, "two-triangles");
  EXPECT_NE(data.find("\n4 atoms\n5 bonds\n4 atom types\n5 bond types\n"), std::string::npos)
      << data;
  // Bond Coeffs: K = k / 2 and r0, in the order of the Bonds section.
  const std::vector<std::string> coeffs = section(data, "Bond Coeffs"),
                                 bonds = section(data, "Bonds");
  ASSERT_EQ(coeffs.size(), 5u);
  ASSERT_EQ(bonds.size(), 5u);
  for (size_t i = 0; i < 5; ++i) {
    const std::vector<double> c = numbers(coeffs[i]), b = numbers(bonds[i]);
    ASSERT_EQ(c.size(), 3u);
    ASSERT_EQ(b.size(), 4u);
    EXPECT_EQ(c[0], i + 1.0);
    EXPECT_EQ(b[0], i + 1.0);
    EXPECT_EQ(b[1], i + 1.0); // one bond type per bond
    const bool diagonal = std::min(b[2], b[3]) == 1 && std::max(b[2], b[3]) == 3; // atoms 1-3
    EXPECT_NEAR(c[1], 0.5 * (diagonal ? k_diag : k_side), 1e-9 * k_side) << coeffs[i];
    EXPECT_NEAR(c[2], diagonal ? std::sqrt(2.0) : 1.0, 1e-15);
  }
  // Atoms: id mol type x y z. Node 0 held in x and y (type 4), node 1 in x and y (bottom, and
  // the right side's ux = 1 mm, so it starts at x = 1.001), node 2 in x (type 2, x = 1.001),
  // node 3 free (type 1).
  const std::vector<std::string> atoms = section(data, "Atoms");
  ASSERT_EQ(atoms.size(), 4u);
  const double expect[4][4] = {{1, 4, 0, 0}, {2, 4, 1.001, 0}, {3, 2, 1.001, 1}, {4, 1, 0, 1}};
  for (int i = 0; i < 4; ++i) {
    const std::vector<double> a = numbers(atoms[i]);
    ASSERT_EQ(a.size(), 6u) << atoms[i];
    EXPECT_EQ(a[0], expect[i][0]);
    EXPECT_EQ(a[2], expect[i][1]) << atoms[i];
    EXPECT_NEAR(a[3], expect[i][2], 1e-15) << atoms[i];
    EXPECT_NEAR(a[4], expect[i][3], 1e-15) << atoms[i];
    EXPECT_EQ(a[5], 0.0);
  }
  // Forces: 1 MPa on the top edge, length 1, t = 0.5: 2.5e5 N to each of nodes 2 and 3, down;
  // then the reference position (the loads' energy is measured from it).
  const std::vector<std::string> forces = section(data, "Forces");
  ASSERT_EQ(forces.size(), 4u);
  const double fy[4] = {0, 0, -2.5e5, -2.5e5}, x0[4] = {0, 1, 1, 0}, y0[4] = {0, 0, 1, 1};
  for (int i = 0; i < 4; ++i) {
    const std::vector<double> f = numbers(forces[i]);
    ASSERT_EQ(f.size(), 5u);
    EXPECT_EQ(f[1], 0.0);
    EXPECT_NEAR(f[2], fy[i], 1e-9) << forces[i];
    EXPECT_EQ(f[3], x0[i]);
    EXPECT_EQ(f[4], y0[i]);
  }
  // The fixes: held components by atom type, after the loads; the loads with their energy.
  const std::string in =
      lammps::input_script(net, lammps::default_settings(net), "n.data", "p.dump");
  const size_t load = in.find("fix load all addforce v_fx v_fy 0.0 energy v_e");
  ASSERT_NE(load, std::string::npos) << in;
  EXPECT_NE(in.find("fix_modify load energy yes"), std::string::npos);
  EXPECT_GT(in.find("group hold_x type 2 4\n"), load);
  EXPECT_NE(in.find("group hold_y type 3 4\n"), std::string::npos);
  EXPECT_GT(in.find("fix hold_x hold_x setforce 0.0 NULL NULL"), load);
  EXPECT_GT(in.find("fix hold_y hold_y setforce NULL 0.0 NULL"), load);
  EXPECT_NE(in.find("dimension 2\n"), std::string::npos);
  EXPECT_NE(in.find("atom_style bond\n"), std::string::npos);
  EXPECT_NE(in.find("bond_style harmonic\n"), std::string::npos);
  // ftol = 1e-6 of the load's 2-norm: 1e-6 * sqrt(2) * 2.5e5
  EXPECT_NEAR(lammps::default_settings(net).force_tolerance, 1e-6 * std::sqrt(2.0) * 2.5e5, 1e-12);
}

// Inclusions: each triangle adds the springs of its own material.
TEST(LammpsNetwork, EachTriangleItsOwnMaterial) {
  mesh::Mesh m = two_triangles();
  m.region = {0, 1};
  const cases::CaseSpec spec = two_triangle_case(
      {{"inclusions", "[{center: [0.3, 0.7], radius: 0.2, youngs_modulus: 3.0e9}]"}});
  const lammps::Network net = lammps::build_network(spec, m);
  const double unit = 1e9 * 0.5 / 0.75;
  for (const lammps::Bond& b : net.bonds) {
    const bool diagonal = b.a == 0 && b.b == 2,
               upper = (b.a == 2 && b.b == 3) || (b.a == 0 && b.b == 3);
    const double k = diagonal ? unit / 6.0 + 3.0 * unit / 6.0
                              : (upper ? 3.0 : 1.0) * unit * std::sqrt(5.0) / 6.0;
    EXPECT_NEAR(b.k, k, 1e-9 * k) << b.a << "-" << b.b;
  }
}

void expect_refused(const std::vector<cases::Override>& set, const std::string& key) {
  try {
    lammps::build_network(two_triangle_case(set), two_triangles());
    FAIL() << "accepted " << set[0].key << "=" << set[0].value;
  } catch (const cases::CaseError& e) {
    EXPECT_EQ(e.key(), key) << e.what();
    EXPECT_NE(std::string(e.what()).find("two-triangles.yaml"), std::string::npos) << e.what();
  }
}

TEST(LammpsNetwork, RefusesWhatItDoesNotModel) {
  expect_refused({{"model.calibration", "exact"}}, "model.calibration");
  expect_refused({{"model.calibration", "dem"}}, "model.calibration"); // ks: not a central force
  expect_refused({{"outputs.curve", "top"}}, "outputs.curve");
  expect_refused({{"boundary_conditions.2", "{on: right, vx: 1.0e-3}"}, {"loading.duration", "1"}},
                 "boundary_conditions");
}

TEST(LammpsNetwork, MalformedDumpNamesTheFile) {
  const lammps::Network net = lammps::build_network(two_triangle_case(), two_triangles());
  const std::string path =
      (fs::temp_directory_path() / ("psm_lammps_dump_" + std::to_string(::getpid()))).string();
  {
    std::ofstream out(path);
    out << "ITEM: TIMESTEP\n0\nITEM: ATOMS id x y\n1 0 0\n2 1 0\n2 1 1\n";
  }
  try {
    lammps::read_displacements(path, net);
    FAIL() << "a repeated atom id was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'2 1 1'"), std::string::npos) << e.what();
  }
  {
    std::ofstream out(path);
    out << "ITEM: ATOMS id x y\n1 0 0\n2 1.5 0\n3 1 1\n4 0 1\n";
  }
  const std::vector<double> u = lammps::read_displacements(path, net);
  EXPECT_EQ(u[2], 0.5); // atom 2 = particle 1: x - reference
  fs::remove(path);
}

int run_adapter(const std::string& args, std::string& output) {
  const std::string log =
      (fs::temp_directory_path() / ("psm_lammps_cli_" + std::to_string(::getpid()))).string();
  const int rc =
      std::system((std::string(PSM_LAMMPS_BINARY) + " " + args + " > " + log + " 2>&1").c_str());
  std::ifstream in(log);
  std::stringstream s;
  s << in.rdbuf();
  output = s.str();
  fs::remove(log);
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// Bad input exits 2 naming file, key and value; the data command writes the files, runs nothing.
TEST(LammpsCli, ExitCodes) {
  const fs::path out = fs::temp_directory_path() / ("psm_lammps_out_" + std::to_string(::getpid()));
  const std::string c = std::string(PSM_CASES_DIR) + "/five-distributions.yaml";
  std::string text;
  EXPECT_EQ(run_adapter("run " + c + " --out " + out.string(), text), 2) << text;
  EXPECT_NE(text.find("model.calibration = exact"), std::string::npos) << text;
  EXPECT_NE(text.find("five-distributions.yaml"), std::string::npos) << text;
  EXPECT_EQ(run_adapter("frobnicate " + c, text), 2) << text;
  EXPECT_EQ(
      run_adapter("data " + c + " --set model.calibration=dem-normal --out " + out.string(), text),
      0)
      << text;
  EXPECT_TRUE(fs::exists(out / "network.data"));
  EXPECT_TRUE(fs::exists(out / "in.lammps"));
  EXPECT_FALSE(fs::exists(out / "summary.json")); // not a run
  fs::remove_all(out);
}

} // namespace
