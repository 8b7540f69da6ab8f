// Gmsh meshes in case files: physical line groups as selectors, surface groups as material
// regions, and the meshes that must be an error: quadrangles (unless split), coincident nodes
// (a cut), an overlapping triangle, two pieces of which one has no support, huge coordinates.
#include "common/cases/scene.h"
#include "common/mesh/io.h"
#include "common/tests/temp_dir.h"

#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>
#include <unistd.h>

namespace psm::cases {
namespace {

namespace fs = std::filesystem;
using psm::testing::TempDir;

const Registries kRegistries{{"exact"}, {"auto"}};

struct GridOptions {
  int n = 4;                 ///< n x n squares on [0, 1]^2
  bool quads = false;        ///< quadrangles instead of two triangles a square
  double scale = 1.0;        ///< coordinates times this
  bool cut = false;          ///< the nodes of the line x = 0.5 doubled (a cut)
  bool second_piece = false; ///< a separate square to the right, x in [2, 3]
};

/// A Gmsh 2.2 mesh of the unit square: physical lines "clamp" (11, x = 0) and "load"
/// (12, x = 1), surface groups "soft" (1, x < 0.5) and "hard" (2, x > 0.5).
std::string grid_msh(const GridOptions& o) {
  const int n = o.n;
  std::ostringstream nodes, elements;
  int n_nodes = 0, n_elements = 0;
  const auto id = [&](int i, int j) { return 1 + j * (n + 1) + i; };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i, ++n_nodes)
      nodes << id(i, j) << ' ' << o.scale * i / n << ' ' << o.scale * j / n << " 0\n";
  // The cut: the right half's nodes on x = 0.5 are copies.
  const int copy0 = 1000;
  if (o.cut)
    for (int j = 0; j <= n; ++j, ++n_nodes)
      nodes << copy0 + j << ' ' << 0.5 << ' ' << static_cast<double>(j) / n << " 0\n";
  const auto node = [&](int i, int j, bool right) {
    return o.cut && right && 2 * i == n ? copy0 + j : id(i, j);
  };
  int e = 0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const bool right = 2 * i >= n;
      const int g = right ? 2 : 1;
      const int a = node(i, j, right), b = node(i + 1, j, right), c = node(i + 1, j + 1, right),
                d = node(i, j + 1, right);
      if (o.quads) {
        elements << ++e << " 3 2 " << g << " 1 " << a << ' ' << b << ' ' << c << ' ' << d << '\n';
      } else {
        elements << ++e << " 2 2 " << g << " 1 " << a << ' ' << b << ' ' << c << '\n';
        elements << ++e << " 2 2 " << g << " 1 " << a << ' ' << c << ' ' << d << '\n';
      }
    }
  for (int j = 0; j < n; ++j) {
    elements << ++e << " 1 2 11 1 " << id(0, j) << ' ' << id(0, j + 1) << '\n';
    elements << ++e << " 1 2 12 2 " << id(n, j) << ' ' << id(n, j + 1) << '\n';
  }
  if (o.second_piece) {
    for (int k = 0; k < 4; ++k, ++n_nodes)
      nodes << 5000 + k << ' ' << (k == 1 || k == 2 ? 3 : 2) << ' ' << (k >= 2 ? 1 : 0) << " 0\n";
    elements << ++e << " 2 2 1 1 5000 5001 5002\n";
    elements << ++e << " 2 2 1 1 5000 5002 5003\n";
  }
  n_elements = e;
  return "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n4\n1 11 \"clamp\"\n"
         "1 12 \"load\"\n2 1 \"soft\"\n2 2 \"hard\"\n$EndPhysicalNames\n$Nodes\n" +
         std::to_string(n_nodes) + "\n" + nodes.str() + "$EndNodes\n$Elements\n" +
         std::to_string(n_elements) + "\n" + elements.str() + "$EndElements\n";
}

/// A Gmsh 2.2 text with one more element line (and its count raised).
std::string with_element(std::string text, const std::string& line) {
  text.insert(text.find("$EndElements"), line + "\n");
  const auto count = text.find("$Elements\n") + 10;
  text.replace(count, text.find('\n', count) - count,
               std::to_string(std::stoi(text.substr(count)) + 1));
  return text;
}

std::string case_text(const std::string& mesh, const std::string& extra = "") {
  return "case: g\ngeometry: {type: gmsh, mesh_file: " + mesh + extra +
         "}\nboundary_conditions:\n  - {on: clamp, ux: 0, uy: 0}\nloads:\n"
         "  - {on: load, traction: [1.0e6, 0]}\n";
}

CaseSpec load(const TempDir& dir, const std::string& text) {
  return load_case(dir.write("g.yaml", text), {}, kRegistries);
}

void expect_error_with(const std::function<void()>& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "no error";
  } catch (const std::exception& e) {
    for (const std::string& p : parts)
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
          << "'" << p << "' not in " << e.what();
  }
}

// Requirement: Gmsh physical line groups select boundary particles and edges by name or tag.
TEST(SceneGmsh, LineGroupsAreSelectors) {
  TempDir dir("gmsh");
  dir.write("grid.msh", grid_msh({}));
  const CaseSpec spec = load(dir, case_text("grid.msh"));
  const mesh::Mesh m = build_mesh(spec);
  const std::vector<int> clamp = select_nodes(m, {"clamp"}, spec.file, "x");
  EXPECT_EQ(clamp.size(), 5u);
  for (int n : clamp)
    EXPECT_EQ(m.points[n].x, 0.0);
  EXPECT_EQ(select_nodes(m, {"12"}, spec.file, "x"), select_nodes(m, {"load"}, spec.file, "x"));
  const std::vector<double> f = build_load_vector(spec, m);
  double fx = 0;
  for (std::size_t i = 0; i < f.size(); i += 2)
    fx += f[i];
  EXPECT_NEAR(fx, 1e6, 1e-6);
  EXPECT_NO_THROW(check_rigid_modes(spec, m, build_constraints(spec, m)));
  // node_tag: the file's tags, kept through the renumbering.
  for (int i = 0; i < m.n_points(); ++i) {
    const long long t = m.node_tag[i] - 1;
    EXPECT_EQ(m.points[i].x, static_cast<double>(t % 5) / 4);
    EXPECT_EQ(m.points[i].y, static_cast<double>(t / 5) / 4);
  }
  const auto q = scene_quantities(spec, m);
  ASSERT_EQ(q.size(), 1u);
  EXPECT_EQ(q[0].first, "mean_edge_length"); // no spacing for a Gmsh mesh
  expect_error_with([&] { select_nodes(m, {"clmap"}, spec.file, "boundary_conditions.0"); },
                    {"boundary_conditions.0.on = clmap", "clamp (11), load (12)"});
}

// Requirement: surface groups can be material regions, by name or tag.
TEST(SceneGmsh, SurfaceGroupsAreRegions) {
  TempDir dir("gmsh");
  dir.write("grid.msh", grid_msh({}));
  const CaseSpec spec =
      load(dir, case_text("grid.msh") + "regions:\n  - {group: hard, youngs_modulus: 1.0e11}\n");
  const mesh::Mesh m = build_mesh(spec);
  const std::vector<model::Material> mat = region_materials(spec);
  ASSERT_EQ(mat.size(), 2u);
  EXPECT_EQ(mat[1].youngs_modulus, 1e11);
  for (int t = 0; t < m.n_triangles(); ++t) {
    const auto& tri = m.triangles[t];
    const double cx = (m.points[tri[0]].x + m.points[tri[1]].x + m.points[tri[2]].x) / 3;
    EXPECT_EQ(m.region[t], cx > 0.5 ? 1 : 0);
  }
  const CaseSpec missing =
      load(dir, case_text("grid.msh") + "regions:\n  - {group: steel, youngs_modulus: 1.0e11}\n");
  expect_error_with([&] { build_mesh(missing); },
                    {"regions.0.group = steel", "soft (1), hard (2)"});
}

// Requirement: quadrangles are an error naming the file and their count; split_quads splits
// each into two triangles.
TEST(SceneGmsh, QuadrangleError) {
  TempDir dir("gmsh");
  dir.write("quads.msh", grid_msh({.quads = true}));
  expect_error_with([&] { build_mesh(load(dir, case_text("quads.msh"))); },
                    {"quads.msh", "16 4-node quadrangles", "geometry.split_quads: true"});
  const mesh::Mesh m = build_mesh(load(dir, case_text("quads.msh", ", split_quads: true")));
  EXPECT_EQ(m.n_triangles(), 32);
}

// Requirement: a cut (coincident nodes), an overlapping triangle and huge coordinates are errors.
TEST(SceneGmsh, NonConformingMeshesAreErrors) {
  TempDir dir("gmsh");
  dir.write("cut.msh", grid_msh({.cut = true}));
  expect_error_with([&] { build_mesh(load(dir, case_text("cut.msh"))); },
                    {"cut.msh", "coincide", "the mesh is cut there"});
  dir.write("big.msh", grid_msh({.scale = 1e300}));
  expect_error_with([&] { build_mesh(load(dir, case_text("big.msh"))); },
                    {"big.msh", "expected |x|, |y| <= 1e6 m"});
  // A triangle over the others without sharing an edge: nodes 1 (0, 0), 9 (0.75, 0.25) and
  // 23 (0.5, 1).
  dir.write("overlap.msh", with_element(grid_msh({}), "99 2 2 1 1 1 9 23"));
  expect_error_with([&] { build_mesh(load(dir, case_text("overlap.msh"))); },
                    {"overlap.msh", "expected a conforming triangulation"});
  dir.write("p2.msh", with_element(grid_msh({}), "98 9 2 1 1 1 2 7 3 8 4"));
  expect_error_with([&] { build_mesh(load(dir, case_text("p2.msh"))); },
                    {"p2.msh", "1 6-node triangles (element type 9) are not supported"});
}

// Requirement: the rigid-mode check is per connected piece; a piece without support is named by
// a particle and its particle count.
TEST(SceneGmsh, PieceWithoutSupport) {
  TempDir dir("gmsh");
  dir.write("two.msh", grid_msh({.second_piece = true}));
  const CaseSpec spec = load(dir, case_text("two.msh"));
  const mesh::Mesh m = build_mesh(spec);
  int n_pieces = 0;
  connected_pieces(m, n_pieces);
  EXPECT_EQ(n_pieces, 2);
  try {
    check_rigid_modes(spec, m, build_constraints(spec, m));
    ADD_FAILURE() << "no error";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), "boundary_conditions");
    for (const char* p : {"translation", "rotation", "the piece of 4 particles",
                          "of 2 unconnected pieces", "particle 500", "on every piece"})
      EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << p << " not in " << e.what();
  }
}

} // namespace
} // namespace psm::cases
