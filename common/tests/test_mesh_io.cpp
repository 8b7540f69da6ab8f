// Mesh checks (validate_and_orient, boundary edges, quality) and file I/O (Gmsh in, VTU out).
#include "common/mesh/io.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include <gtest/gtest.h>

namespace psm::mesh {
namespace {

const std::string data = PSM_TEST_DATA;

/// The unit square as two counter-clockwise triangles.
Mesh square() {
  Mesh m;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

/// A 3 x 3 grid of points, 8 counter-clockwise triangles.
Mesh grid3() {
  Mesh m;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      m.points.push_back({double(i), double(j)});
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      const int a = 3 * j + i;
      m.triangles.push_back({a, a + 1, a + 4});
      m.triangles.push_back({a, a + 4, a + 3});
    }
  return m;
}

std::string error_of(Mesh m, const std::string& source) {
  try {
    validate_and_orient(m, source);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

std::string read_error(const std::string& file) {
  try {
    read_gmsh(data + "/" + file);
  } catch (const MeshError& e) {
    return e.what();
  }
  return "";
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(Validate, AcceptsAndKeepsAValidMesh) {
  Mesh m = grid3();
  const auto before = m.triangles;
  EXPECT_NO_THROW(validate_and_orient(m, "grid3"));
  EXPECT_EQ(m.triangles, before);
  EXPECT_EQ(m.region, std::vector<int>(8, 0)); // filled in
}

TEST(Validate, DegenerateTriangleIsNamed) {
  Mesh m = grid3();
  m.points.push_back({3, 0});
  m.triangles.push_back({1, 2, 9}); // (1,0), (2,0), (3,0): collinear
  const std::string e = error_of(m, "my-source.msh");
  EXPECT_TRUE(contains(e, "my-source.msh")) << e;
  EXPECT_TRUE(contains(e, "triangle 8")) << e;
  EXPECT_TRUE(contains(e, "degenerate")) << e;
  EXPECT_TRUE(contains(e, "nodes 1 (1, 0) 2 (2, 0) 9 (3, 0)")) << e;
  EXPECT_TRUE(contains(e, "zero area")) << e;
  // Tiny but nonzero is degenerate too (relative to the mean area).
  Mesh tiny = grid3();
  tiny.points.push_back({2.5, 1e-12});
  tiny.triangles.push_back({1, 2, 9});
  EXPECT_TRUE(contains(error_of(tiny, "t"), "degenerate"));
}

TEST(Validate, InvertedTriangleInCounterClockwiseMeshIsNamed) {
  Mesh m = grid3();
  std::swap(m.triangles[5][1], m.triangles[5][2]);
  const std::string e = error_of(m, "inverted-case");
  EXPECT_TRUE(contains(e, "inverted-case: triangle 5")) << e;
  EXPECT_TRUE(contains(e, "inverted")) << e;
  EXPECT_TRUE(contains(e, "signed area -0.5")) << e;
  EXPECT_TRUE(contains(e, "expected > 0")) << e;
}

TEST(Validate, OutOfRangeIndexAndUnusedPoint) {
  Mesh m = square();
  m.triangles[1][2] = 4;
  const std::string e = error_of(m, "oor");
  EXPECT_TRUE(contains(e, "oor: triangle 1")) << e;
  EXPECT_TRUE(contains(e, "out of range")) << e;
  Mesh neg = square();
  neg.triangles[0][0] = -1;
  EXPECT_TRUE(contains(error_of(neg, "neg"), "triangle 0")) << error_of(neg, "neg");
  Mesh unused = square();
  unused.points.push_back({5, 5});
  EXPECT_TRUE(contains(error_of(unused, "u"), "point 4")) << error_of(unused, "u");
  Mesh empty;
  EXPECT_THROW(validate_and_orient(empty, "empty"), MeshError);
}

TEST(Validate, OverlappingTrianglesAreRejected) {
  Mesh m = square();
  m.triangles.push_back({0, 1, 3}); // covers triangle 0 partly, same direction on edge 0-1
  const std::string e = error_of(m, "fold");
  EXPECT_TRUE(contains(e, "overlaps")) << e;
}

TEST(Validate, ClockwiseMeshIsFlipped) {
  Mesh m = grid3();
  for (auto& t : m.triangles)
    std::swap(t[0], t[1]);
  for (int t = 0; t < m.n_triangles(); ++t)
    ASSERT_LT(m.signed_area(t), 0);
  validate_and_orient(m, "cw");
  for (int t = 0; t < m.n_triangles(); ++t)
    EXPECT_GT(m.signed_area(t), 0);
}

TEST(Mesh, BoundaryEdgesHaveTheDomainOnTheLeft) {
  const Mesh m = grid3();
  const auto edges = boundary_edges(m);
  ASSERT_EQ(edges.size(), 8u);
  double total = 0;
  for (const BoundaryEdge& e : edges) {
    const Point a = m.points[e.a], b = m.points[e.b];
    total += std::hypot(b.x - a.x, b.y - a.y);
    // The domain's centre (1, 1) is to the left of every boundary edge of this convex mesh.
    EXPECT_GT((b.x - a.x) * (1 - a.y) - (b.y - a.y) * (1 - a.x), 0);
    const auto& t = m.triangles[e.triangle];
    EXPECT_TRUE((t[0] == e.a || t[1] == e.a || t[2] == e.a) &&
                (t[0] == e.b || t[1] == e.b || t[2] == e.b));
  }
  EXPECT_EQ(total, 8.0);
}

TEST(Mesh, QualityOfKnownTriangles) {
  Mesh m;
  m.points = {{0, 0}, {2, 0}, {0, 1}, {-0.25, 0.5}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}}; // a right triangle and an obtuse isosceles one
  const MeshQuality q = quality(m);
  const double deg = 180 / std::numbers::pi;
  EXPECT_EQ(q.n_points, 4);
  EXPECT_EQ(q.n_triangles, 2);
  EXPECT_NEAR(q.min_angle_deg, std::atan(0.5) * deg, 1e-9);
  EXPECT_NEAR(q.max_angle_deg, 2 * std::atan(2.0) * deg, 1e-9);
  EXPECT_NEAR(q.obtuse_fraction, 0.5, 1e-15); // the right angle is not obtuse
  const double slant = std::hypot(0.25, 0.5);
  EXPECT_NEAR(q.min_edge, slant, 1e-15);
  EXPECT_NEAR(q.max_edge, std::sqrt(5.0), 1e-15);
  EXPECT_NEAR(q.mean_edge, (2 + std::sqrt(5.0) + 1 + 2 * slant) / 5, 1e-15); // 5 distinct
  EXPECT_TRUE(contains(to_string(q), "2 triangles")) << to_string(q);
}

TEST(Gmsh, VersionsTwoAndFourReadTheSame) {
  const Mesh a = read_gmsh(data + "/square_v22.msh");
  const Mesh b = read_gmsh(data + "/square_v41.msh");
  for (const Mesh* m : {&a, &b}) {
    ASSERT_EQ(m->n_points(), 4); // node 50 is used by no triangle: dropped
    ASSERT_EQ(m->n_triangles(), 2);
    EXPECT_EQ(m->points[2].x, 1.0);
    EXPECT_EQ(m->points[2].y, 1.0);
    EXPECT_EQ(m->triangles[0], (std::array<int, 3>{0, 1, 2}));
    EXPECT_EQ(m->triangles[1], (std::array<int, 3>{0, 2, 3}));
    EXPECT_EQ(m->region, (std::vector<int>{5, 6}));
  }
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(a.points[i].x, b.points[i].x);
    EXPECT_EQ(a.points[i].y, b.points[i].y);
  }
  EXPECT_TRUE(contains(a.origin, "square_v22.msh"));
}

TEST(Gmsh, ConstantZAndClockwiseAreAccepted) {
  const Mesh m = read_gmsh(data + "/square_z_cw.msh");
  ASSERT_EQ(m.n_triangles(), 2);
  for (int t = 0; t < 2; ++t)
    EXPECT_GT(m.signed_area(t), 0); // flipped
  EXPECT_EQ(m.region, (std::vector<int>{5, 6}));
}

TEST(Gmsh, MalformedFilesNameTheFileAndLine) {
  struct Case {
    const char* file;
    const char* where;
    const char* what;
  };
  const Case cases[] = {
      {"bad_count.msh", ":10:", "expected node 5 of 5"},
      {"bad_unknown_node.msh", ":14:", "unknown node tag 99"},
      {"bad_truncated.msh", ":19:", "unexpected end of file in $Elements"},
      {"bad_missing_nodes.msh", ":4:", "$Elements before $Nodes"},
      {"bad_number.msh", ":8:", "found 'abc'"},
      {"bad_binary.msh", ":2:", "binary .msh not supported, save as ASCII"},
      {"bad_version.msh", ":2:", "expected 2.2 or 4.1"},
      {"bad_z.msh", ":8:", "z = 0.25"},
      {"no_such_file.msh", "", "cannot open"},
  };
  for (const Case& c : cases) {
    const std::string e = read_error(c.file);
    EXPECT_TRUE(contains(e, data + "/" + c.file + c.where)) << c.file << ": " << e;
    EXPECT_TRUE(contains(e, c.what)) << c.file << ": " << e;
  }
  const std::string e = read_error("bad_degenerate.msh");
  EXPECT_TRUE(contains(e, "bad_degenerate.msh: triangle 2")) << e;
  EXPECT_TRUE(contains(e, "degenerate")) << e;
}

class Vtu : public ::testing::Test {
protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("psm_mesh_vtu_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
            "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  bool no_temporary_left() const {
    for (const auto& f : std::filesystem::directory_iterator(dir_))
      if (contains(f.path().filename().string(), ".tmp")) return false;
    return true;
  }
  std::filesystem::path dir_;
};

std::size_t count(const std::string& s, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = s.find(part); at != std::string::npos; at = s.find(part, at + 1))
    ++n;
  return n;
}

TEST_F(Vtu, WritesPointsCellsAndFields) {
  Mesh m = square();
  m.region = {3, 4};
  const std::string path = (dir_ / "out" / "square.vtu").string();
  write_vtu(path, m,
            {{"displacement", 2, {10, 11, 12, 13, 14, 15, 16, 17}}, {"damage", 1, {0, .1, .2, .3}}},
            {{"stress", 3, {1, 2, 3, 4, 5, 6}}});
  std::ifstream in(path);
  ASSERT_TRUE(in) << path;
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  EXPECT_TRUE(contains(text, "<VTKFile type=\"UnstructuredGrid\""));
  EXPECT_TRUE(contains(text, "NumberOfPoints=\"4\" NumberOfCells=\"2\""));
  EXPECT_TRUE(contains(text, "Name=\"displacement\" NumberOfComponents=\"3\"")); // 2 -> 3
  EXPECT_TRUE(contains(text, "Name=\"damage\" NumberOfComponents=\"1\""));
  EXPECT_TRUE(contains(text, "Name=\"stress\" NumberOfComponents=\"3\""));
  EXPECT_TRUE(contains(text, "<DataArray type=\"Int32\" Name=\"region\""));
  EXPECT_TRUE(contains(text, " 16 17 0\n"));        // point 3's displacement, z = 0 added
  EXPECT_TRUE(contains(text, "          1 1 0\n")); // point 2 at z = 0
  EXPECT_TRUE(contains(text, "          0 2 3\n")); // connectivity of triangle 1
  EXPECT_EQ(count(text, "          5\n"), 2u);      // two VTK_TRIANGLE cell types
  EXPECT_EQ(count(text, "<DataArray"), 8u);         // 2 point + region + 1 cell + points + 3 cells
  EXPECT_EQ(count(text, "</DataArray>"), 8u);
  EXPECT_TRUE(contains(text, "</VTKFile>"));
  EXPECT_TRUE(no_temporary_left());
}

TEST_F(Vtu, WrongFieldSizeLeavesNoFile) {
  const std::string path = (dir_ / "bad.vtu").string();
  EXPECT_THROW(write_vtu(path, square(), {{"u", 2, {1, 2, 3}}}, {}), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(path));
  EXPECT_TRUE(no_temporary_left());
}

} // namespace
} // namespace psm::mesh
