// Domains: rectangle and dog-bone against hand formulas, point queries, validation.
#include "common/mesh/geometry.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace psm::mesh {
namespace {

constexpr double pi = std::numbers::pi;

// The dog-bone of docs/cases.md (dogbone-tension), in metres.
constexpr double L = 0.150, W_grip = 0.050, W_gauge = 0.025, G = 0.050, R = 0.025;

Domain paper_dogbone() {
  return Domain::dogbone(L, W_grip, W_gauge, G, R);
}

TEST(Geometry, RectangleAreaPerimeterBox) {
  const Domain d = Domain::rectangle(0.0, 0.0, 0.1, 0.2);
  EXPECT_NEAR(d.area(), 0.02, 1e-16);
  EXPECT_NEAR(d.perimeter(), 0.6, 1e-15);
  const BoundingBox b = d.bounding_box();
  EXPECT_EQ(b.x_min, 0.0);
  EXPECT_EQ(b.y_min, 0.0);
  EXPECT_EQ(b.x_max, 0.1);
  EXPECT_EQ(b.y_max, 0.2);
  EXPECT_TRUE(d.is_axis_aligned_rectangle());
}

TEST(Geometry, RectangleContainsAndDistance) {
  const Domain d = Domain::rectangle(0.0, 0.0, 0.1, 0.2);
  EXPECT_TRUE(d.contains({0.05, 0.1}));
  EXPECT_NEAR(d.distance_to_boundary({0.05, 0.1}), 0.05, 1e-15);
  EXPECT_NEAR(d.distance_to_boundary({0.02, 0.19}), 0.01, 1e-15);
  EXPECT_TRUE(d.contains({0.0, 0.1})); // on the boundary counts as inside
  EXPECT_TRUE(d.contains({0.1, 0.2})); // a corner
  EXPECT_EQ(d.distance_to_boundary({0.0, 0.1}), 0.0);
  EXPECT_FALSE(d.contains({-0.01, 0.1}));
  EXPECT_FALSE(d.contains({0.05, 0.2000001}));
  EXPECT_NEAR(d.distance_to_boundary({-0.01, 0.1}), 0.01, 1e-15);
  EXPECT_NEAR(d.distance_to_boundary({0.13, 0.24}), 0.05, 1e-15); // nearest: the corner
  // A ray through a vertex height must not double count.
  EXPECT_TRUE(d.contains({0.05, 1e-300}));
  EXPECT_FALSE(d.contains({-0.05, 0.0}));
}

TEST(Geometry, PointAtAndArcLengthAreInverse) {
  const Domain d = Domain::rectangle(1.0, 2.0, 3.0, 4.0);
  EXPECT_EQ(d.point_at(0.0).x, 1.0);
  EXPECT_EQ(d.point_at(0.0).y, 2.0);
  EXPECT_NEAR(d.point_at(4.0).x, 4.0, 1e-15); // 3 along the bottom, 1 up the right side
  EXPECT_NEAR(d.point_at(4.0).y, 3.0, 1e-15);
  EXPECT_NEAR(d.point_at(d.perimeter() + 1.5).x, 2.5, 1e-15); // wraps around
  EXPECT_NEAR(d.point_at(-1.0).y, 3.0, 1e-15);                // 1 before the end: left side
  for (double s : {0.3, 3.5, 7.9, 10.2, 13.99})
    EXPECT_NEAR(d.arc_length_of(d.point_at(s)), s, 1e-12);
  const Domain bone = paper_dogbone();
  for (int k = 0; k < 50; ++k) {
    const double s = bone.perimeter() * (k + 0.5) / 50;
    const Point p = bone.point_at(s);
    EXPECT_LT(bone.distance_to_boundary(p), 1e-15);
    EXPECT_NEAR(bone.arc_length_of(p), s, 1e-12);
  }
}

TEST(Geometry, DogboneMatchesHandFormulas) {
  const Domain d = paper_dogbone();
  const double gh = W_grip / 2, ga = W_gauge / 2, off = gh - ga;
  // Fillet: R cos(theta) = off - R, so theta = 120 degrees and the arc sweeps 60 degrees.
  const double theta = std::acos(off / R - 1);
  EXPECT_NEAR(theta, 2 * pi / 3, 1e-15);
  const double rise = R * std::sin(theta);
  const double grip_side = L / 2 - G / 2 - rise;
  const double perimeter = 2 * W_grip + 4 * grip_side + 2 * G + 4 * R * (pi - theta);
  // Material removed beside each fillet: the integral over its height of (grip x - arc x).
  const double notch = (off - R) * rise + rise / 2 * std::sqrt(R * R - rise * rise) +
                       R * R / 2 * std::asin(rise / R);
  const double area = W_grip * L - 2 * off * G - 4 * notch;
  EXPECT_NEAR(d.perimeter(), perimeter, 1e-12 * perimeter);
  EXPECT_NEAR(d.area(), area, 1e-12 * area);
  EXPECT_NEAR(area, 5482.2e-6, 0.1e-6); // 7500 - 1250 - 4 x 191.94 mm^2

  const BoundingBox b = d.bounding_box();
  EXPECT_NEAR(b.x_min, -gh, 1e-15);
  EXPECT_NEAR(b.x_max, gh, 1e-15);
  EXPECT_EQ(b.y_min, 0.0);
  EXPECT_EQ(b.y_max, L);
  EXPECT_FALSE(d.is_axis_aligned_rectangle());

  int n_arcs = 0;
  for (const Curve& c : d.boundary())
    if (const auto* a = std::get_if<Arc>(&c)) {
      ++n_arcs;
      EXPECT_NEAR(std::abs(a->angle_end - a->angle_begin), pi / 3, 1e-15);
      EXPECT_NEAR(a->radius, R, 0);
      // One end on the gauge side, tangent there (the centre level with it), the other on
      // the grip side.
      const Point p0 = curve_point(c, 0.0), p1 = curve_point(c, 1.0);
      const double x_gauge = std::min(std::abs(p0.x), std::abs(p1.x));
      const double x_grip = std::max(std::abs(p0.x), std::abs(p1.x));
      EXPECT_NEAR(x_gauge, ga, 1e-15);
      EXPECT_NEAR(x_grip, gh, 1e-15);
    }
  EXPECT_EQ(n_arcs, 4);
}

TEST(Geometry, DogboneContainsAndDistance) {
  const Domain d = paper_dogbone();
  EXPECT_TRUE(d.contains({0.0, 0.075}));
  EXPECT_NEAR(d.distance_to_boundary({0.0, 0.075}), 0.0125, 1e-15);
  EXPECT_FALSE(d.contains({0.02, 0.075})); // beside the gauge
  EXPECT_NEAR(d.distance_to_boundary({0.02, 0.075}), 0.0075, 1e-15);
  EXPECT_TRUE(d.contains({0.02, 0.01})); // in the lower grip
  EXPECT_TRUE(d.contains({-0.024, 0.149}));
  EXPECT_TRUE(d.contains({0.0, 0.0})); // on the bottom edge
  // In the notch beside the upper right fillet: 1 mm outside the arc, along its radius.
  const Point c{0.0125 + R, 0.100};
  const double phi = 150 * pi / 180;
  const Point out{c.x + (R - 0.001) * std::cos(phi), c.y + (R - 0.001) * std::sin(phi)};
  const Point in{c.x + (R + 0.001) * std::cos(phi), c.y + (R + 0.001) * std::sin(phi)};
  EXPECT_FALSE(d.contains(out));
  EXPECT_TRUE(d.contains(in));
  EXPECT_NEAR(d.distance_to_boundary(out), 0.001, 1e-15);
  EXPECT_NEAR(d.distance_to_boundary(in), 0.001, 1e-15);
}

TEST(Geometry, DogboneRejectsImpossibleFillet) {
  EXPECT_THROW(Domain::dogbone(L, W_grip, W_gauge, G, 0.010), std::invalid_argument);
  EXPECT_THROW(Domain::dogbone(L, W_gauge, W_grip, G, R), std::invalid_argument);
  EXPECT_THROW(Domain::dogbone(0.080, W_grip, W_gauge, G, R), std::invalid_argument);
}

TEST(Geometry, DiskFromTwoArcs) {
  const double r = 0.3;
  const Domain d({Arc{{1.0, 1.0}, r, 0.0, pi}, Arc{{1.0, 1.0}, r, pi, 2 * pi}});
  EXPECT_NEAR(d.area(), pi * r * r, 1e-15);
  EXPECT_NEAR(d.perimeter(), 2 * pi * r, 1e-15);
  EXPECT_NEAR(d.bounding_box().y_max, 1.3, 1e-15);
  EXPECT_NEAR(d.bounding_box().x_min, 0.7, 1e-15);
  EXPECT_TRUE(d.contains({1.0, 1.29}));
  EXPECT_TRUE(d.contains({1.0, 1.0}));
  EXPECT_FALSE(d.contains({1.22, 1.22}));
  EXPECT_NEAR(d.distance_to_boundary({1.0, 1.0}), r, 1e-15);
  EXPECT_NEAR(d.distance_to_boundary({1.5, 1.0}), 0.2, 1e-15);
  // The ray from these points passes through the arcs' junction (polar angle 0 and pi).
  EXPECT_TRUE(d.contains({0.9, 1.0}));
  EXPECT_FALSE(d.contains({0.5, 1.0}));
}

TEST(Geometry, CurveLengthAndPoint) {
  const Curve s = Segment{{0.0, 0.0}, {3.0, 4.0}};
  EXPECT_EQ(curve_length(s), 5.0);
  EXPECT_EQ(curve_point(s, 1.0).x, 3.0);
  EXPECT_EQ(curve_point(s, 0.5).y, 2.0);
  const Curve a = Arc{{0.0, 0.0}, 2.0, pi / 2, 0.0}; // clockwise quarter
  EXPECT_NEAR(curve_length(a), pi, 1e-15);
  EXPECT_NEAR(curve_point(a, 0.5).x, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(curve_point(a, 1.0).x, 2.0, 1e-15);
  // A horizontal segment keeps its y exactly at every t.
  const Curve h = Segment{{0.1, 0.2}, {0.7, 0.2}};
  for (double t : {0.1, 0.3, 0.7})
    EXPECT_EQ(curve_point(h, t).y, 0.2);
}

TEST(Geometry, RejectsOpenOrClockwiseLoops) {
  try {
    Domain d({Segment{{0, 0}, {1, 0}}, Segment{{1, 0}, {1, 1}}, Segment{{1, 1.001}, {0, 0}}});
    FAIL() << "an open loop was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("curve 1 ends at"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Domain({Segment{{0, 0}, {0, 1}}, Segment{{0, 1}, {1, 1}}, Segment{{1, 1}, {0, 0}}}),
               std::invalid_argument); // clockwise
  EXPECT_THROW(Domain({}), std::invalid_argument);
  EXPECT_THROW(Domain::rectangle(0, 0, -1, 1), std::invalid_argument);
  // A rotated square is a rectangle but not an axis-aligned one.
  const Domain rotated({Segment{{0, 0}, {1, 1}}, Segment{{1, 1}, {0, 2}}, Segment{{0, 2}, {-1, 1}},
                        Segment{{-1, 1}, {0, 0}}});
  EXPECT_FALSE(rotated.is_axis_aligned_rectangle());
  EXPECT_NEAR(rotated.area(), 2.0, 1e-15);
}

} // namespace
} // namespace psm::mesh
