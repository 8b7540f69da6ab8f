// The five particle distributions (docs/cases.md, D1-D5) and the elastic-block lattice.
#include "common/mesh/distributions.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <gtest/gtest.h>

namespace psm::mesh {
namespace {

/// Compensated sum: 10^3..10^6 nearly equal areas summed naively drift by ~1e-12 relative.
struct KahanSum {
  double sum = 0.0, c = 0.0;
  void add(double v) {
    const double y = v - c, t = sum + y;
    c = (t - sum) - y;
    sum = t;
  }
};

double total_area(const Mesh& m) {
  KahanSum s;
  for (int t = 0; t < m.n_triangles(); ++t)
    s.add(m.signed_area(t));
  return s.sum;
}

double length(const Mesh& m, int a, int b) {
  return std::hypot(m.points[b].x - m.points[a].x, m.points[b].y - m.points[a].y);
}

Mesh make(const Domain& d, Distribution dist, double h, std::uint64_t seed = 1,
          Renumbering r = Renumbering::hilbert) {
  ParticleOptions o;
  o.distribution = dist;
  o.spacing = h;
  o.seed = seed;
  o.renumbering = r;
  return generate(d, o);
}

const Domain& rectangle() {
  static const Domain d = Domain::rectangle(0.0, 0.0, 0.1, 0.2);
  return d;
}
const Domain& dogbone() {
  static const Domain d = Domain::dogbone(0.150, 0.050, 0.025, 0.050, 0.025);
  return d;
}

TEST(Distributions, Registry) {
  const std::vector<std::string> names = distribution_names();
  EXPECT_EQ(names, (std::vector<std::string>{"hex", "grid", "mesh", "packed", "jitter"}));
  const char* labels[] = {"D1", "D2", "D3", "D4", "D5"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto d = find_distribution(names[i]);
    ASSERT_TRUE(d.has_value()) << names[i];
    EXPECT_EQ(info(*d).name, names[i]);
    EXPECT_EQ(info(*d).label, labels[i]);
    EXPECT_FALSE(info(*d).help.empty());
  }
  EXPECT_FALSE(find_distribution("hexagonal").has_value());
  EXPECT_FALSE(find_distribution("").has_value());
  EXPECT_TRUE(info(Distribution::packed).random);
  EXPECT_TRUE(info(Distribution::jitter).random);
  EXPECT_FALSE(info(Distribution::hex).random);
  EXPECT_FALSE(info(Distribution::mesh).random);
  EXPECT_EQ(distribution_registry().size(), 5u);
}

TEST(Distributions, RejectsBadSpacing) {
  EXPECT_THROW(make(rectangle(), Distribution::hex, 0.0), std::invalid_argument);
  EXPECT_THROW(make(rectangle(), Distribution::hex, -1.0), std::invalid_argument);
  EXPECT_THROW(make(rectangle(), Distribution::hex, 1e-7), std::invalid_argument); // 2e12
}

class EveryDistribution : public ::testing::TestWithParam<Distribution> {};

TEST_P(EveryDistribution, RectangleAtFiveMillimetres) {
  const double h = 0.005;
  const Domain& d = rectangle();
  Mesh m = make(d, GetParam(), h);
  SCOPED_TRACE(m.origin);
  EXPECT_EQ(m.origin, std::string(info(GetParam()).name) + " h=0.005 seed=1");
  ASSERT_GT(m.n_triangles(), 1000);
  ASSERT_EQ(m.region.size(), m.triangles.size());

  // Counter-clockwise, valid (validation of an already valid mesh changes nothing).
  for (int t = 0; t < m.n_triangles(); ++t)
    ASSERT_GT(m.signed_area(t), 0.0) << t;
  Mesh copy = m;
  EXPECT_NO_THROW(validate_and_orient(copy, "copy"));
  EXPECT_EQ(copy.triangles, m.triangles);

  // The triangles tile the domain.
  EXPECT_NEAR(total_area(m), d.area(), 1e-12 * d.area());

  // Boundary edges: their nodes on the boundary, their midpoints too (a straight side is fully
  // covered by edges along it, none cuts a corner), and together exactly the perimeter.
  const double tol = 1e-12 * 0.2;
  KahanSum perimeter;
  for (const BoundaryEdge& e : boundary_edges(m)) {
    const Point a = m.points[e.a], b = m.points[e.b];
    EXPECT_LT(d.distance_to_boundary(a), tol);
    EXPECT_LT(d.distance_to_boundary(b), tol);
    EXPECT_LT(d.distance_to_boundary({(a.x + b.x) / 2, (a.y + b.y) / 2}), tol);
    perimeter.add(length(m, e.a, e.b));
  }
  EXPECT_NEAR(perimeter.sum, d.perimeter(), 1e-12 * d.perimeter());

  // No duplicate particles, spacing near h, no degenerate triangle.
  std::set<std::pair<double, double>> unique;
  for (const Point& p : m.points)
    unique.insert({p.x, p.y});
  EXPECT_EQ(unique.size(), m.points.size());
  const MeshQuality q = quality(m);
  EXPECT_NEAR(q.mean_edge, h, 0.25 * h) << to_string(q);
  EXPECT_GT(q.min_angle_deg, 0.0);
  EXPECT_GT(q.min_edge, 0.1 * h);
  std::printf("  [%s] %s\n", m.origin.c_str(), to_string(q).c_str());
}

TEST_P(EveryDistribution, DogboneAtTwoAndAHalfMillimetres) {
  const double h = 0.0025;
  const Domain& d = dogbone();
  Mesh m = make(d, GetParam(), h);
  SCOPED_TRACE(m.origin);
  for (int t = 0; t < m.n_triangles(); ++t)
    ASSERT_GT(m.signed_area(t), 0.0) << t;
  // Chords in place of arcs: the area is short by the chords' segments only.
  EXPECT_NEAR(total_area(m), d.area(), 0.005 * d.area());
  const double tol = 1e-12 * 0.15;
  for (const BoundaryEdge& e : boundary_edges(m)) {
    EXPECT_LT(d.distance_to_boundary(m.points[e.a]), tol);
    EXPECT_LT(d.distance_to_boundary(m.points[e.b]), tol);
  }
  for (const Point& p : m.points)
    EXPECT_TRUE(d.contains(p));
  // The corners (curve ends) are particles.
  for (const Curve& c : d.boundary()) {
    const Point corner = curve_point(c, 0.0);
    double best = INFINITY;
    for (const Point& p : m.points)
      best = std::min(best, std::hypot(p.x - corner.x, p.y - corner.y));
    EXPECT_LT(best, tol);
  }
  const MeshQuality q = quality(m);
  EXPECT_GT(q.min_angle_deg, 5.0) << to_string(q);
  EXPECT_NEAR(q.mean_edge, h, 0.25 * h) << to_string(q);
  std::printf("  [dog-bone %s] %s\n", m.origin.c_str(), to_string(q).c_str());
}

TEST_P(EveryDistribution, DiskIsCoveredAllAround) {
  // A convex curved boundary: the hex rows cross its top and bottom at a shallow angle, where
  // extra boundary particles are needed.
  const double h = 0.005, r = 0.05, pi = 3.14159265358979323846;
  const Domain d({Arc{{0.0, 0.0}, r, 0.0, pi}, Arc{{0.0, 0.0}, r, pi, 2 * pi}});
  const Mesh m = make(d, GetParam(), h);
  EXPECT_NEAR(total_area(m), d.area(), 0.005 * d.area());
  double longest = 0;
  for (const BoundaryEdge& e : boundary_edges(m)) {
    EXPECT_LT(d.distance_to_boundary(m.points[e.a]), 1e-12 * 2 * r);
    longest = std::max(longest, length(m, e.a, e.b));
  }
  EXPECT_LT(longest, 1.6 * h);
  EXPECT_GT(quality(m).min_angle_deg, 10.0);
}

TEST_P(EveryDistribution, SameSeedSameMesh) {
  const Mesh a = make(rectangle(), GetParam(), 0.005, 7);
  const Mesh b = make(rectangle(), GetParam(), 0.005, 7);
  ASSERT_EQ(a.n_points(), b.n_points());
  for (int i = 0; i < a.n_points(); ++i) {
    ASSERT_EQ(a.points[i].x, b.points[i].x); // bit for bit
    ASSERT_EQ(a.points[i].y, b.points[i].y);
  }
  EXPECT_EQ(a.triangles, b.triangles);
  const Mesh c = make(rectangle(), GetParam(), 0.005, 8);
  bool differs = c.n_points() != a.n_points();
  for (int i = 0; !differs && i < a.n_points(); ++i)
    differs = a.points[i].x != c.points[i].x || a.points[i].y != c.points[i].y;
  EXPECT_EQ(differs, info(GetParam()).random);
}

TEST_P(EveryDistribution, RenumberingKeepsTheMeshAndImprovesLocality) {
  const Mesh plain = make(rectangle(), GetParam(), 0.005, 1, Renumbering::none);
  // A shuffled numbering as the baseline for locality.
  Mesh shuffled = plain;
  std::vector<int> perm(plain.n_points());
  for (int i = 0; i < plain.n_points(); ++i)
    perm[i] = i;
  std::uint64_t s = 12345;
  for (int i = plain.n_points() - 1; i > 0; --i) {
    s = s * 6364136223846793005ULL + 1442695040888963407ULL;
    std::swap(perm[i], perm[static_cast<int>((s >> 33) % static_cast<std::uint64_t>(i + 1))]);
  }
  for (int i = 0; i < plain.n_points(); ++i)
    shuffled.points[perm[i]] = plain.points[i];
  for (auto& t : shuffled.triangles)
    for (int& v : t)
      v = perm[v];

  Mesh ordered = shuffled;
  const std::vector<int> new_index = renumber(ordered, Renumbering::hilbert);
  EXPECT_NO_THROW(validate_and_orient(ordered, "renumbered"));
  ASSERT_EQ(ordered.n_points(), plain.n_points());
  ASSERT_EQ(ordered.n_triangles(), plain.n_triangles());
  for (int i = 0; i < shuffled.n_points(); ++i) {
    EXPECT_EQ(ordered.points[new_index[i]].x, shuffled.points[i].x);
    EXPECT_EQ(ordered.points[new_index[i]].y, shuffled.points[i].y);
  }
  // The same triangles (as sets of positions, orientation kept), so the same areas and edges.
  auto triangle_set = [](const Mesh& m) {
    std::multiset<std::vector<std::pair<double, double>>> set;
    for (int t = 0; t < m.n_triangles(); ++t) {
      std::vector<std::pair<double, double>> v;
      const auto& tri = m.triangles[t];
      const int first =
          static_cast<int>(std::min_element(tri.begin(), tri.end(),
                                            [&](int a, int b) {
                                              return std::pair(m.points[a].x, m.points[a].y) <
                                                     std::pair(m.points[b].x, m.points[b].y);
                                            }) -
                           tri.begin());
      for (int k = 0; k < 3; ++k) {
        const Point p = m.points[tri[(first + k) % 3]];
        v.push_back({p.x, p.y});
      }
      set.insert(v);
    }
    return set;
  };
  EXPECT_TRUE(triangle_set(ordered) == triangle_set(plain));
  EXPECT_NEAR(total_area(ordered), total_area(plain), 1e-15);

  auto mean_gap = [](const Mesh& m) {
    double sum = 0;
    for (const auto& t : m.triangles)
      for (int k = 0; k < 3; ++k)
        sum += std::abs(t[k] - t[(k + 1) % 3]);
    return sum / (3.0 * m.n_triangles());
  };
  // Hilbert order: about 10x smaller gaps than a random numbering on ~1000 particles.
  EXPECT_LT(mean_gap(ordered), 0.2 * mean_gap(shuffled));

  Mesh untouched = shuffled;
  const std::vector<int> identity = renumber(untouched, Renumbering::none);
  for (int i = 0; i < untouched.n_points(); ++i)
    EXPECT_EQ(identity[i], i);
  EXPECT_EQ(untouched.triangles, shuffled.triangles);
}

INSTANTIATE_TEST_SUITE_P(All, EveryDistribution,
                         ::testing::Values(Distribution::hex, Distribution::grid,
                                           Distribution::mesh, Distribution::packed,
                                           Distribution::jitter),
                         [](const auto& p) { return std::string(psm::mesh::info(p.param).name); });

TEST(Distributions, ElasticBlockLattice) {
  // docs/cases.md, elastic-block: 18 cm x 10 sqrt(3) cm, side 2 cm: 115 nodes, 190 triangles, all
  // equilateral but the 30-60-90 half triangles at the sides (2 per row, 10 rows).
  const Domain d = Domain::rectangle(0.0, 0.0, 0.18, 0.1 * std::sqrt(3.0));
  const Mesh m = make(d, Distribution::hex, 0.02);
  EXPECT_EQ(m.n_points(), 115);
  EXPECT_EQ(m.n_triangles(), 190);
  const MeshQuality q = quality(m);
  EXPECT_NEAR(q.min_angle_deg, 30.0, 1e-9);
  EXPECT_NEAR(q.max_angle_deg, 90.0, 1e-9);
  int n_equilateral = 0, n_half = 0;
  for (const auto& t : m.triangles) {
    double e[3];
    for (int k = 0; k < 3; ++k)
      e[k] = length(m, t[k], t[(k + 1) % 3]);
    std::sort(e, e + 3);
    if (std::abs(e[0] - 0.02) < 1e-12 && std::abs(e[2] - 0.02) < 1e-12)
      ++n_equilateral;
    else if (std::abs(e[0] - 0.01) < 1e-12 && std::abs(e[1] - 0.01 * std::sqrt(3.0)) < 1e-12 &&
             std::abs(e[2] - 0.02) < 1e-12)
      ++n_half;
  }
  EXPECT_EQ(n_equilateral, 170);
  EXPECT_EQ(n_half, 20);
  EXPECT_NEAR(total_area(m), d.area(), 1e-13 * d.area());
}

TEST(Distributions, GridOnRectangleAlternatesDiagonals) {
  const Mesh m = make(rectangle(), Distribution::grid, 0.005);
  EXPECT_EQ(m.n_points(), 21 * 41);
  EXPECT_EQ(m.n_triangles(), 2 * 20 * 40);
  const MeshQuality q = quality(m);
  EXPECT_NEAR(q.min_angle_deg, 45.0, 1e-9);
  EXPECT_NEAR(q.max_angle_deg, 90.0, 1e-9);
  // Diagonal directions: (+1, +1) and (+1, -1) equally often.
  std::map<int, int> n_dir;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const Point a = m.points[t[k]], b = m.points[t[(k + 1) % 3]];
      const double dx = b.x - a.x, dy = b.y - a.y;
      if (std::abs(dx) > 1e-6 && std::abs(dy) > 1e-6) ++n_dir[(dx > 0) == (dy > 0) ? 1 : -1];
    }
  EXPECT_EQ(n_dir[1], n_dir[-1]);
  EXPECT_EQ(n_dir[1] + n_dir[-1], 2 * 20 * 40); // one diagonal per triangle
}

TEST(Distributions, MeshHasItsMinimumAngle) {
  for (const Domain* d : {&rectangle(), &dogbone()}) {
    const Mesh m = make(*d, Distribution::mesh, 0.0025);
    EXPECT_GT(quality(m).min_angle_deg, 27.5);
  }
}

TEST(Distributions, PackedKeepsItsMinimumDistance) {
  const double h = 0.005;
  const Mesh m = make(rectangle(), Distribution::packed, h, 3);
  // r = 0.85 h between every two particles (boundary particles are h apart here).
  EXPECT_GE(quality(m).min_edge, 0.85 * h * (1 - 1e-12));
}

TEST(Distributions, JitterMovesOnlyInteriorParticlesByAtMostPointThreeH) {
  const double h = 0.005;
  const Mesh hex = make(rectangle(), Distribution::hex, h, 1, Renumbering::none);
  const Mesh jit = make(rectangle(), Distribution::jitter, h, 1, Renumbering::none);
  ASSERT_EQ(hex.n_points(), jit.n_points());
  int n_moved = 0;
  for (int i = 0; i < hex.n_points(); ++i) {
    const Point a = hex.points[i], b = jit.points[i];
    const double move = std::hypot(b.x - a.x, b.y - a.y);
    EXPECT_LE(move, 0.3 * h * (1 + 1e-12));
    if (rectangle().distance_to_boundary(a) < 1e-12)
      EXPECT_EQ(move, 0.0);
    else
      EXPECT_GE(rectangle().distance_to_boundary(b), 0.1 * h);
    n_moved += move > 0;
  }
  EXPECT_GT(n_moved, hex.n_points() / 2);
}

} // namespace
} // namespace psm::mesh
