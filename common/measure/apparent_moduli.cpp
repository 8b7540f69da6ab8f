#include "common/measure/apparent_moduli.h"

#include "common/cases/scene.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace psm::measure {

namespace {
double mean_component(const std::vector<int>& nodes, const std::vector<double>& u, int comp) {
  double s = 0.0;
  for (int n : nodes)
    s += u[2 * n + comp];
  return s / static_cast<double>(nodes.size());
}
} // namespace

ApparentModuli apparent_moduli(const cases::CaseSpec& spec, const mesh::Mesh& mesh,
                               const std::vector<double>& u) {
  const std::vector<int> top = cases::select_nodes(mesh, {"top"}, spec.file, "outputs");
  const std::vector<int> left = cases::select_nodes(mesh, {"left"}, spec.file, "outputs");
  const std::vector<int> right = cases::select_nodes(mesh, {"right"}, spec.file, "outputs");
  double sigma_c = 0.0;
  for (const cases::Load& l : spec.loads)
    if (l.on.where == "top" && l.kind == cases::Load::Kind::traction && !l.has_expressions())
      sigma_c = std::abs(l.traction_y);
  if (sigma_c == 0.0)
    throw cases::CaseError(
        spec.file, "outputs.apparent_moduli", "true",
        "needs a uniform vertical traction (numbers) on the top side (loads: on: top)");
  double x_min = mesh.points[0].x, x_max = x_min, y_min = mesh.points[0].y, y_max = y_min;
  for (const mesh::Point& p : mesh.points) {
    x_min = std::min(x_min, p.x), x_max = std::max(x_max, p.x);
    y_min = std::min(y_min, p.y), y_max = std::max(y_max, p.y);
  }
  const double w = x_max - x_min, h = y_max - y_min;
  const double v_top = mean_component(top, u, 1);
  const double u_spread = mean_component(right, u, 0) - mean_component(left, u, 0);
  ApparentModuli a;
  a.e2 = sigma_c / std::abs(v_top / h);                 // Eq. 34 with H (docs/cases.md)
  a.nu2 = std::abs(u_spread / w) / std::abs(v_top / h); // Eq. 34 with W, H (docs/cases.md)
  a.e2_exact = model::apparent_youngs_modulus(spec.material);
  a.nu2_exact = model::apparent_poissons_ratio(spec.material);
  a.e2_error = std::abs(a.e2 - a.e2_exact) / a.e2_exact;
  a.nu2_error = std::abs(a.nu2 - a.nu2_exact) / a.nu2_exact;
  // Reuss bound: the uniform stress sigma_yy = -sigma_c is statically admissible (bottom on
  // rollers, sides free), so by the complementary-energy principle the work-conjugate apparent
  // modulus is at least 1 / sum_t (A_t / A) / E2_t (E2_t = E2 of triangle t's material).
  const std::vector<model::Material> materials = cases::region_materials(spec);
  double area = 0.0, compliance = 0.0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::array<int, 3>& tri = mesh.triangles[t];
    const mesh::Point &p = mesh.points[tri[0]], &q = mesh.points[tri[1]], &r = mesh.points[tri[2]];
    const double a_t = 0.5 * std::abs((q.x - p.x) * (r.y - p.y) - (r.x - p.x) * (q.y - p.y));
    const int region = mesh.region.empty() ? 0 : mesh.region[t];
    area += a_t;
    compliance += a_t / model::apparent_youngs_modulus(materials.at(region));
    if (region != 0) a.inclusion_area_fraction += a_t;
  }
  a.e2_reuss = area / compliance;
  a.inclusion_area_fraction /= area;
  return a;
}

std::vector<std::pair<std::string, double>> apparent_moduli_quantities(const cases::CaseSpec& spec,
                                                                       const ApparentModuli& a) {
  if (!spec.inclusions.empty())
    return {{"E2", a.e2},
            {"nu2", a.nu2},
            {"E2_reuss", a.e2_reuss},
            {"E2_over_reuss", a.e2 / a.e2_reuss},
            {"inclusion_area_fraction", a.inclusion_area_fraction}};
  return {{"E2", a.e2},
          {"E2_exact", a.e2_exact},
          {"E2_error", a.e2_error},
          {"nu2", a.nu2},
          {"nu2_exact", a.nu2_exact},
          {"nu2_error", a.nu2_error},
          {"E2_reuss", a.e2_reuss}};
}

} // namespace psm::measure
