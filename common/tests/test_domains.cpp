// General domains: an outer loop with holes (circles and polygons), a disc, curve names, the
// validation of loops, and all five distributions on them.
#include "common/mesh/distributions.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace psm::mesh {
namespace {

constexpr double pi = std::numbers::pi;

BoundaryLoop polygon(std::vector<Point> p, std::string name = "") {
  BoundaryLoop l;
  for (std::size_t i = 0; i < p.size(); ++i)
    l.curves.push_back({Segment{p[i], p[(i + 1) % p.size()]}, ""});
  l.name = std::move(name);
  return l;
}

BoundaryLoop circle(Point c, double r, std::string name = "") {
  return BoundaryLoop{{NamedCurve{Arc{c, r, 0.0, 2 * pi}, ""}}, std::move(name)};
}

/// A 0.2 x 0.1 plate with a circular hole (r = 0.02 at (0.05, 0.05)) and a square hole
/// (0.04 x 0.04 centred at (0.14, 0.05)), the square given counter-clockwise (it is reversed).
Domain plate_with_holes() {
  BoundaryLoop outer = polygon({{0, 0}, {0.2, 0}, {0.2, 0.1}, {0, 0.1}});
  outer.curves[0].name = "bottom-edge";
  return Domain(outer, {circle({0.05, 0.05}, 0.02, "bore"),
                        polygon({{0.12, 0.03}, {0.16, 0.03}, {0.16, 0.07}, {0.12, 0.07}})});
}

TEST(Domains, AreaOfAPlateWithHoles) {
  const Domain d = plate_with_holes();
  EXPECT_NEAR(d.area(), 0.02 - pi * 0.02 * 0.02 - 0.04 * 0.04, 1e-15);
  EXPECT_NEAR(d.perimeter(), 0.6 + 2 * pi * 0.02 + 0.16, 1e-14);
  EXPECT_EQ(d.n_loops(), 3);
  EXPECT_FALSE(d.contains({0.05, 0.05})); // in the bore
  EXPECT_FALSE(d.contains({0.14, 0.05})); // in the square hole
  EXPECT_TRUE(d.contains({0.1, 0.05}));
  EXPECT_TRUE(d.contains({0.05, 0.07})); // on the bore
  EXPECT_NEAR(d.distance_to_boundary({0.05, 0.08}), 0.01, 1e-15);
}

TEST(Domains, NamesAndOrientation) {
  const Domain d = plate_with_holes();
  EXPECT_EQ(d.loop_name(0), "outer");
  EXPECT_EQ(d.loop_name(1), "bore");
  EXPECT_EQ(d.loop_name(2), "hole-2");
  EXPECT_EQ(d.curves_named("bottom-edge"), std::vector<int>{0});
  EXPECT_EQ(d.curves_named("outer").size(), 4u);
  EXPECT_EQ(d.curves_named("bore"), std::vector<int>{4});
  EXPECT_EQ(d.curves_named("bore-0"), std::vector<int>{4});
  EXPECT_EQ(d.curves_named("hole-2").size(), 4u);
  EXPECT_TRUE(d.curves_named("hole-7").empty());
  // The square hole was given counter-clockwise: reversed, its curve names kept with them.
  const Segment& s = std::get<Segment>(d.boundary()[d.curves_named("hole-2-0")[0]]);
  EXPECT_EQ(s.a.x, 0.16);
  EXPECT_EQ(s.b.x, 0.12);
  // The domain lies to the left of every curve: the bore runs clockwise.
  const Arc& a = std::get<Arc>(d.boundary()[4]);
  EXPECT_LT(a.angle_end, a.angle_begin);
  const std::vector<std::string> names = d.names();
  EXPECT_EQ(names.front(), "outer");
  EXPECT_NE(std::find(names.begin(), names.end(), "outer-1"), names.end());
}

TEST(Domains, Disc) {
  const Domain d = Domain::disc({1.0, 2.0}, 0.5);
  EXPECT_NEAR(d.area(), pi * 0.25, 1e-15);
  EXPECT_EQ(d.curve_names(), std::vector<std::string>{"outer-0"});
  EXPECT_TRUE(d.contains({1.0, 2.0}));
  EXPECT_FALSE(d.contains({1.0, 2.6}));
}

void expect_invalid(const std::function<void()>& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no error, expected one with '" << part << "'";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(Domains, InvalidLoopsAreRejected) {
  const BoundaryLoop square = polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  expect_invalid([&] { Domain(square, {circle({2, 0.5}, 0.1)}); }, "not inside the outer loop");
  expect_invalid([&] { Domain(square, {circle({0.95, 0.5}, 0.1)}); }, "meet at");
  expect_invalid(
      [&] {
        Domain(square, {circle({0.5, 0.5}, 0.2), circle({0.6, 0.5}, 0.2)});
      },
      "meet at");
  expect_invalid(
      [&] {
        Domain(square, {circle({0.5, 0.5}, 0.3), circle({0.5, 0.5}, 0.1)});
      },
      "lies inside hole");
  expect_invalid([&] { Domain(polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}), {}); }, "meet at");
  BoundaryLoop open = square;
  std::get<Segment>(open.curves[2].curve).b = {0.0, 1.001};
  expect_invalid([&] { Domain(open, {}); }, "expected a closed loop");
  expect_invalid(
      [&] {
        Domain(square, {circle({0.3, 0.3}, 0.1, "a"), circle({0.7, 0.7}, 0.1, "a")});
      },
      "two loops are named 'a'");
  BoundaryLoop named = square;
  named.curves[1].name = "hole-1";
  expect_invalid([&] { Domain(named, {circle({0.3, 0.3}, 0.1)}); }, "has the name of loop");
  // A tiny gap (1e-12 of the size) is closed.
  BoundaryLoop almost = square;
  std::get<Segment>(almost.curves[2].curve).b = {1e-12, 1.0};
  EXPECT_NO_THROW(Domain(almost, {}));
}

class OnEveryDistribution : public ::testing::TestWithParam<Distribution> {};

// Requirement: every distribution meshes a domain with holes: particles on every curve, hole
// boundaries included, no triangle in a hole, the mesh's area that of the polygonal domain.
TEST_P(OnEveryDistribution, PlateWithHoles) {
  const Domain d = plate_with_holes();
  ParticleOptions o;
  o.distribution = GetParam();
  o.spacing = 0.005;
  const Mesh m = generate(d, o);
  const double tol = 1e-9 * d.size();
  for (int c = 0; c < static_cast<int>(d.boundary().size()); ++c) {
    int on = 0;
    for (const Point& p : m.points)
      on += d.distance_to_curve(c, p) <= tol;
    EXPECT_GE(on, 3) << d.curve_names()[c];
  }
  double area = 0.0;
  for (int t = 0; t < m.n_triangles(); ++t) {
    area += m.signed_area(t);
    const auto& tri = m.triangles[t];
    const Point c{(m.points[tri[0]].x + m.points[tri[1]].x + m.points[tri[2]].x) / 3,
                  (m.points[tri[0]].y + m.points[tri[1]].y + m.points[tri[2]].y) / 3};
    ASSERT_TRUE(d.contains(c)) << "triangle " << t;
  }
  // The bore is a polygon of chords: its area is larger by at most the segments' sagittas.
  EXPECT_GT(area, d.area());
  EXPECT_LT(area, d.area() + 2 * pi * 0.02 * 0.005 * 0.005 / (8 * 0.02) * 2);
  EXPECT_EQ(m.node_tag.size(), m.points.size());
}

TEST_P(OnEveryDistribution, Disc) {
  ParticleOptions o;
  o.distribution = GetParam();
  o.spacing = 0.01;
  const Mesh m = generate(Domain::disc({0, 0}, 0.1), o);
  double area = 0.0;
  for (int t = 0; t < m.n_triangles(); ++t)
    area += m.signed_area(t);
  EXPECT_NEAR(area, pi * 0.01, 0.01 * pi * 0.01);
}

INSTANTIATE_TEST_SUITE_P(All, OnEveryDistribution,
                         ::testing::Values(Distribution::hex, Distribution::grid,
                                           Distribution::mesh, Distribution::packed,
                                           Distribution::jitter),
                         [](const auto& info) { return std::string(mesh::info(info.param).name); });

} // namespace
} // namespace psm::mesh
