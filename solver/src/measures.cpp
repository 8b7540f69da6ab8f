#include "solver/src/measures.h"

#include <algorithm>
#include <cmath>

#include "common/case/scene.h"

namespace psm::spring {

namespace {
double mean_component(const std::vector<int>& nodes, const std::vector<double>& u, int comp) {
  double s = 0.0;
  for (int n : nodes) s += u[2 * n + comp];
  return s / static_cast<double>(nodes.size());
}
}  // namespace

ApparentModuli apparent_moduli(const cases::CaseSpec& spec, const mesh::Mesh& mesh,
                               const std::vector<double>& u) {
  const std::vector<int> top = cases::select_nodes(mesh, {"top"}, spec.file, "outputs");
  const std::vector<int> left = cases::select_nodes(mesh, {"left"}, spec.file, "outputs");
  const std::vector<int> right = cases::select_nodes(mesh, {"right"}, spec.file, "outputs");
  double sigma_c = 0.0;
  for (const cases::Load& l : spec.loads)
    if (l.on.where == "top") sigma_c = std::abs(l.traction_y);
  if (sigma_c == 0.0)
    throw cases::CaseError(spec.file, "outputs.apparent_moduli", "true",
                           "needs a vertical traction on the top side (loads: on: top)");
  double x_min = mesh.points[0].x, x_max = x_min, y_min = mesh.points[0].y, y_max = y_min;
  for (const mesh::Point& p : mesh.points) {
    x_min = std::min(x_min, p.x), x_max = std::max(x_max, p.x);
    y_min = std::min(y_min, p.y), y_max = std::max(y_max, p.y);
  }
  const double w = x_max - x_min, h = y_max - y_min;
  const double v_top = mean_component(top, u, 1);
  const double u_spread = mean_component(right, u, 0) - mean_component(left, u, 0);
  ApparentModuli a;
  a.e2 = sigma_c / std::abs(v_top / h);                   // cases.md §2 (Eq. 34 with H)
  a.nu2 = std::abs(u_spread / w) / std::abs(v_top / h);  // cases.md §2 (Eq. 34 with W, H)
  a.e2_exact = cases::apparent_youngs_modulus(spec.material);
  a.nu2_exact = cases::apparent_poissons_ratio(spec.material);
  a.e2_error = std::abs(a.e2 - a.e2_exact) / a.e2_exact;
  a.nu2_error = std::abs(a.nu2 - a.nu2_exact) / a.nu2_exact;
  return a;
}

FieldDifference component_difference(const std::vector<double>& a, const std::vector<double>& b,
                                     int component) {
  double max_b = 0.0, max_d = 0.0, sum2 = 0.0;
  const size_t n = b.size() / 2;
  for (size_t i = 0; i < n; ++i) {
    const double d = a[2 * i + component] - b[2 * i + component];
    max_b = std::max(max_b, std::abs(b[2 * i + component]));
    max_d = std::max(max_d, std::abs(d));
    sum2 += d * d;
  }
  FieldDifference f;
  if (max_b > 0.0) {
    f.max_relative = max_d / max_b;
    f.rms_relative = std::sqrt(sum2 / static_cast<double>(n)) / max_b;
  }
  return f;
}

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double max_b = 0.0, max_d = 0.0;
  for (size_t i = 0; i < b.size(); ++i) {
    max_b = std::max(max_b, std::abs(b[i]));
    max_d = std::max(max_d, std::abs(a[i] - b[i]));
  }
  return max_b > 0.0 ? max_d / max_b : max_d;
}

}  // namespace psm::spring
