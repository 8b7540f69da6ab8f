// The exact solution of a case and the error norms against it: the consistency checks of the
// closed form, and the summary quantities both solvers write (exact.h).
#include "common/cases/exact.h"
#include "common/cases/scene.h"
#include "common/cases/schema.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace psm::cases {

ExactField::ExactField(const CaseSpec& spec)
    : ux_(compile_xy(spec, spec.exact.ux, "exact.ux")),
      uy_(compile_xy(spec, spec.exact.uy, "exact.uy")),
      sxx_(compile_xy(spec, spec.exact.sxx, "exact.sxx")),
      syy_(compile_xy(spec, spec.exact.syy, "exact.syy")),
      sxy_(compile_xy(spec, spec.exact.sxy, "exact.sxy")) {}

Eigen::Vector2d ExactField::displacement(double x, double y) const {
  return {ux_(x, y), uy_(x, y)};
}

Eigen::Vector3d ExactField::stress(double x, double y) const {
  return {sxx_(x, y), syy_(x, y), sxy_(x, y)};
}

Eigen::Matrix3d elasticity_matrix(const model::Material& m) {
  const double e = m.youngs_modulus, nu = m.poissons_ratio;
  Eigen::Matrix3d d = Eigen::Matrix3d::Zero();
  if (m.plane_state == model::PlaneState::plane_stress) {
    const double f = e / (1.0 - nu * nu);
    d << f, f * nu, 0.0, f * nu, f, 0.0, 0.0, 0.0, f * (1.0 - nu) / 2.0;
  } else {
    const double f = e / ((1.0 + nu) * (1.0 - 2.0 * nu));
    d << f * (1.0 - nu), f * nu, 0.0, f * nu, f * (1.0 - nu), 0.0, 0.0, 0.0,
        f * (1.0 - 2.0 * nu) / 2.0;
  }
  return d;
}

std::vector<Eigen::Matrix3d> region_elasticity(const CaseSpec& spec) {
  std::vector<Eigen::Matrix3d> d;
  for (const model::Material& m : region_materials(spec))
    d.push_back(elasticity_matrix(m));
  return d;
}

namespace {

/// d f / d(x or y) at (x, y) by the fourth-order central difference with step h:
/// (-f(+2h) + 8 f(+h) - 8 f(-h) + f(-2h)) / (12 h).
double derivative(const expr::Expression& f, double x, double y, int along, double h) {
  const auto at = [&](double s) { return along == 0 ? f(x + s, y) : f(x, y + s); };
  return (-at(2 * h) + 8 * at(h) - 8 * at(-h) + at(-2 * h)) / (12 * h);
}

std::string where(double x, double y) {
  std::ostringstream s;
  s.precision(6);
  s << "(" << x << ", " << y << ")";
  return s.str();
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

} // namespace

void check_exact_solution(const CaseSpec& spec, const mesh::Mesh& mesh) {
  const Exact& x = spec.exact;
  const expr::Expression ux = compile_xy(spec, x.ux, "exact.ux"),
                         uy = compile_xy(spec, x.uy, "exact.uy"),
                         sxx = compile_xy(spec, x.sxx, "exact.sxx"),
                         syy = compile_xy(spec, x.syy, "exact.syy"),
                         sxy = compile_xy(spec, x.sxy, "exact.sxy");
  const mesh::BoundingBox box = bounding_box(mesh);
  const double size = std::hypot(box.x_max - box.x_min, box.y_max - box.y_min);
  const double h = 1e-4 * size; // the difference step: truncation ~ h^4, round-off ~ eps / h
  std::vector<SpatialValue> bx, by;
  for (std::size_t k = 0; k < spec.loads.size(); ++k)
    if (spec.loads[k].kind == Load::Kind::body_force) {
      const Load& l = spec.loads[k];
      const std::string key = "loads." + std::to_string(k) + ".body_force.";
      bx.emplace_back(spec, l.body_x, l.expression_x, key + "0");
      by.emplace_back(spec, l.body_y, l.expression_y, key + "1");
    }
  const std::vector<Eigen::Matrix3d> region_d = region_elasticity(spec);
  const int n_samples = std::min(64, mesh.n_triangles());
  struct Sample {
    double x, y;
    Eigen::Vector3d given, from_u; // sigma as given, D eps(u)
    Eigen::Vector2d residual;      // div sigma + b
  };
  std::vector<Sample> samples;
  double sigma_max = 0.0;
  for (int k = 0; k < n_samples; ++k) {
    const int t = static_cast<int>(static_cast<long long>(k) * mesh.n_triangles() / n_samples);
    Sample s{0.0, 0.0, {}, {}, {}};
    for (int i : mesh.triangles[t])
      s.x += mesh.points[i].x / 3.0, s.y += mesh.points[i].y / 3.0;
    s.given = Eigen::Vector3d(sxx(s.x, s.y), syy(s.x, s.y), sxy(s.x, s.y));
    // eps = (du_x/dx, du_y/dy, du_x/dy + du_y/dx)
    const Eigen::Vector3d eps(derivative(ux, s.x, s.y, 0, h), derivative(uy, s.x, s.y, 1, h),
                              derivative(ux, s.x, s.y, 1, h) + derivative(uy, s.x, s.y, 0, h));
    s.from_u = norms::elasticity_of(mesh, region_d, t) * eps;
    // div sigma + b = (ds_xx/dx + ds_xy/dy + b_x, ds_xy/dx + ds_yy/dy + b_y)
    s.residual = Eigen::Vector2d(derivative(sxx, s.x, s.y, 0, h) + derivative(sxy, s.x, s.y, 1, h),
                                 derivative(sxy, s.x, s.y, 0, h) + derivative(syy, s.x, s.y, 1, h));
    for (std::size_t b = 0; b < bx.size(); ++b)
      s.residual += Eigen::Vector2d(bx[b](s.x, s.y), by[b](s.x, s.y));
    sigma_max = std::max(sigma_max, s.given.cwiseAbs().maxCoeff());
    samples.push_back(s);
  }
  const char* names[3] = {"exact.sxx", "exact.syy", "exact.sxy"};
  const double scale = sigma_max > 0.0 ? sigma_max : 1.0;
  for (const Sample& s : samples) {
    for (int c = 0; c < 3; ++c) {
      const double off = std::abs(s.given[c] - s.from_u[c]);
      if (!(off <= 1e-6 * scale))
        throw CaseError(spec.file, names[c],
                        c == 0   ? x.sxx
                        : c == 1 ? x.syy
                                 : x.sxy,
                        "is not D eps(exact.ux, exact.uy) at " + where(s.x, s.y) + ": " +
                            fmt(s.given[c]) + " Pa against " + fmt(s.from_u[c]) +
                            " Pa (D of material." + to_string(spec.material.plane_state) +
                            "; the displacement's strain by central differences)");
    }
    for (int c = 0; c < 2; ++c)
      if (!(std::abs(s.residual[c]) <= 1e-6 * scale / size))
        throw CaseError(spec.file, "exact", "",
                        std::string("the exact stress is not in equilibrium with the body forces "
                                    "at ") +
                            where(s.x, s.y) + ": div sigma + b = " + fmt(s.residual[c]) +
                            " N/m^3 in " + (c == 0 ? "x" : "y") + " (expected 0; largest stress " +
                            fmt(sigma_max) + " Pa over a size of " + fmt(size) + " m)");
  }
  // The prescribed displacements are the exact solution's (symmetry conditions included).
  const model::Constraints constraints = build_constraints(spec, mesh);
  double u_max = 0.0;
  for (const mesh::Point& p : mesh.points)
    u_max = std::max({u_max, std::abs(ux(p.x, p.y)), std::abs(uy(p.x, p.y))});
  for (std::size_t k = 0; k < constraints.dofs.size(); ++k) {
    if (!constraints.velocities.empty() && constraints.velocities[k] != 0.0) continue;
    const int node = constraints.dofs[k] / 2, c = constraints.dofs[k] % 2;
    const mesh::Point& p = mesh.points[node];
    const double exact = c == 0 ? ux(p.x, p.y) : uy(p.x, p.y);
    if (!(std::abs(constraints.values[k] - exact) <= 1e-9 * u_max + 1e-300))
      throw CaseError(spec.file, c == 0 ? "exact.ux" : "exact.uy", c == 0 ? x.ux : x.uy,
                      "differs from the prescribed displacement at the particle " +
                          where(p.x, p.y) + ": " + fmt(exact) + " m against " +
                          fmt(constraints.values[k]) +
                          " m (the boundary conditions must be the exact solution's)");
  }
}

std::vector<std::pair<std::string, double>>
norm_quantities(const CaseSpec& spec, const mesh::Mesh& mesh, const norms::DiscreteSolution& uh) {
  std::vector<std::pair<std::string, double>> q;
  if (!spec.exact.given()) return q;
  check_exact_solution(spec, mesh);
  const ExactField exact(spec);
  const std::vector<Eigen::Matrix3d> region_d = region_elasticity(spec);
  const norms::ErrorNorms e = norms::error_norms(mesh, uh, region_d, exact);
  q.push_back({"l2_error", e.l2_error});
  q.push_back({"l2_error_relative", e.l2_exact > 0 ? e.l2_error / e.l2_exact : e.l2_error});
  q.push_back({"energy_error", e.energy_error});
  q.push_back({"energy_error_relative",
               e.energy_exact > 0 ? e.energy_error / e.energy_exact : e.energy_error});
  if (spec.exact.has_stress_point) {
    const norms::PointStress p =
        norms::point_stress(mesh, uh, region_d, exact, spec.exact.point_x, spec.exact.point_y);
    const std::string name(model::name_of(spec.exact.stress_component));
    const int c = static_cast<int>(spec.exact.stress_component); // sxx, syy, sxy: 0, 1, 2
    if (p.exact[c] == 0.0)
      throw CaseError(spec.file, "exact.stress_component", name,
                      "is 0 at the particle nearest to exact.stress_point, " +
                          where(mesh.points[p.node].x, mesh.points[p.node].y) +
                          ": its relative error means nothing (choose another point or "
                          "component)");
    q.push_back({"point_stress", p.computed[c]});
    q.push_back({"point_stress_exact", p.exact[c]});
    q.push_back(
        {"point_stress_error", std::abs(p.computed[c] - p.exact[c]) / std::abs(p.exact[c])});
    q.push_back({"point_stress_distance", p.distance});
  }
  return q;
}

std::vector<std::pair<std::string, double>>
norm_quantities(const CaseSpec& spec, const mesh::Mesh& mesh, const std::vector<double>& u) {
  if (!spec.exact.given()) return {};
  return norm_quantities(spec, mesh, norms::P1Solution(mesh, u));
}

} // namespace psm::cases
