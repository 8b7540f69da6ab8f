#include "common/cases/results.h"

#include "common/cases/results_vtu.h"
#include "common/cases/scene.h"
#include "common/io/atomic_file.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace psm::cases {

const std::vector<std::string>& stress_names() {
  static const std::vector<std::string> names = {"sxx", "syy", "sxy", "szz", "s1", "s2"};
  return names;
}

double out_of_plane_stress(const model::Material& m, double sxx, double syy) {
  // Plane strain: eps_zz = 0 gives sigma_zz = nu (sxx + syy); plane stress: sigma_zz = 0.
  return m.plane_state == model::PlaneState::plane_strain ? m.poissons_ratio * (sxx + syy) : 0.0;
}

StressState stress_state(double sxx, double syy, double sxy, double szz) {
  StressState s{sxx, syy, sxy, szz, 0.0, 0.0};
  const double centre = 0.5 * (sxx + syy), radius = std::hypot(0.5 * (sxx - syy), sxy);
  s.s1 = centre + radius; // Mohr's circle: the in-plane principal stresses
  s.s2 = centre - radius;
  return s;
}

StressState stress_state(const model::Material& m, double sxx, double syy, double sxy) {
  return stress_state(sxx, syy, sxy, out_of_plane_stress(m, sxx, syy));
}

std::vector<StressState> cst_stresses(const CaseSpec& spec, const mesh::Mesh& mesh,
                                      const std::vector<double>& u) {
  const std::vector<model::Material> materials = region_materials(spec);
  std::vector<StressState> out(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const std::array<int, 3>& tri = mesh.triangles[t];
    const mesh::Point &p0 = mesh.points[tri[0]], &p1 = mesh.points[tri[1]],
                      &p2 = mesh.points[tri[2]];
    const double two_a = (p1.x - p0.x) * (p2.y - p0.y) - (p2.x - p0.x) * (p1.y - p0.y);
    // dN_i/dx = (y_j - y_k) / 2A, dN_i/dy = (x_k - x_j) / 2A, (i, j, k) cyclic
    const double bx[3] = {(p1.y - p2.y) / two_a, (p2.y - p0.y) / two_a, (p0.y - p1.y) / two_a};
    const double by[3] = {(p2.x - p1.x) / two_a, (p0.x - p2.x) / two_a, (p1.x - p0.x) / two_a};
    double exx = 0.0, eyy = 0.0, gxy = 0.0;
    for (int c = 0; c < 3; ++c) { // Eq. eps = B u
      const double ux = u[2 * tri[c]], uy = u[2 * tri[c] + 1];
      exx += bx[c] * ux, eyy += by[c] * uy, gxy += by[c] * ux + bx[c] * uy;
    }
    const model::Material& m =
        materials.at(mesh.region.empty() ? 0 : static_cast<std::size_t>(mesh.region[t]));
    const double e = m.youngs_modulus, nu = m.poissons_ratio;
    double d11, d12;
    if (m.plane_state == model::PlaneState::plane_strain) {
      const double f = e / ((1 + nu) * (1 - 2 * nu)); // plane strain D (docs/results.md)
      d11 = f * (1 - nu), d12 = f * nu;
    } else {
      const double f = e / (1 - nu * nu); // plane stress D (docs/results.md)
      d11 = f, d12 = f * nu;
    }
    const double d33 = e / (2 * (1 + nu)); // the shear modulus in both plane states
    out[t] = stress_state(m, d11 * exx + d12 * eyy, d12 * exx + d11 * eyy, d33 * gxy);
  }
  return out;
}

std::vector<StressState> particle_average(const mesh::Mesh& mesh,
                                          const std::vector<StressState>& triangle) {
  std::vector<StressState> sum(mesh.points.size());
  std::vector<double> area(mesh.points.size(), 0.0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const double a = std::abs(mesh.signed_area(static_cast<int>(t)));
    const StressState& s = triangle[t];
    for (int p : mesh.triangles[t]) {
      StressState& q = sum[p];
      q.sxx += a * s.sxx, q.syy += a * s.syy, q.sxy += a * s.sxy, q.szz += a * s.szz;
      area[p] += a;
    }
  }
  std::vector<StressState> out(mesh.points.size());
  for (std::size_t p = 0; p < out.size(); ++p) {
    const double w = area[p] > 0.0 ? 1.0 / area[p] : 0.0;
    out[p] = stress_state(w * sum[p].sxx, w * sum[p].syy, w * sum[p].sxy, w * sum[p].szz);
  }
  return out;
}

std::vector<ReactionGroup> reaction_groups(const CaseSpec& spec, const mesh::Mesh& mesh) {
  std::vector<ReactionGroup> groups;
  std::vector<bool> counted(2 * mesh.points.size(), false);
  for (std::size_t k = 0; k < spec.boundary_conditions.size(); ++k) {
    const BoundaryCondition& bc = spec.boundary_conditions[k];
    const std::string name = bc.on.where == "point" ? "point-" + std::to_string(k) : bc.on.where;
    const std::vector<int> nodes =
        select_nodes(mesh, bc.on, spec.file, "boundary_conditions." + std::to_string(k));
    for (int c = 0; c < 2; ++c) {
      if (!(c == 0 ? bc.has_ux || bc.has_vx : bc.has_uy || bc.has_vy)) continue;
      const std::string key = "reaction_" + name + (c == 0 ? "_x" : "_y");
      auto g = std::find_if(groups.begin(), groups.end(),
                            [&](const ReactionGroup& r) { return r.key == key; });
      if (g == groups.end()) g = groups.insert(groups.end(), ReactionGroup{key, {}});
      for (int n : nodes) {
        const int d = 2 * n + c;
        if (counted[d]) continue; // a dof constrained twice counts for the first condition
        counted[d] = true;
        g->dofs.push_back(d);
      }
    }
  }
  return groups;
}

std::vector<std::string> reaction_keys(const std::vector<ReactionGroup>& groups) {
  std::vector<std::string> keys;
  for (const ReactionGroup& g : groups)
    keys.push_back(g.key);
  return keys;
}

std::vector<double> reactions(const std::vector<ReactionGroup>& groups,
                              const std::vector<double>& f_int, const std::vector<double>& f_ext,
                              double load_factor) {
  std::vector<double> r;
  for (const ReactionGroup& g : groups) {
    double sum = 0.0;
    for (int d : g.dofs)
      sum += f_int[d] - load_factor * f_ext[d]; // f_int = f_ext + r
    r.push_back(sum);
  }
  return r;
}

std::vector<std::pair<std::string, double>> reaction_quantities(const CaseSpec& spec,
                                                                const mesh::Mesh& mesh,
                                                                const std::vector<double>& f_int,
                                                                const std::vector<double>& f_ext) {
  const std::vector<ReactionGroup> groups = reaction_groups(spec, mesh);
  const std::vector<double> r = reactions(groups, f_int, f_ext);
  std::vector<std::pair<std::string, double>> out;
  for (std::size_t g = 0; g < groups.size(); ++g)
    out.emplace_back(groups[g].key, r[g]);
  return out;
}

io::CurvePoint static_curve_point(const CaseSpec& spec, const mesh::Mesh& mesh,
                                  const std::vector<double>& u, const std::vector<double>& f_int) {
  const model::CurveSide side = curve_side(spec, mesh);
  io::CurvePoint p;
  p.step = 1;
  p.time = spec.loading.duration;
  for (int n : side.nodes) {
    const std::size_t d = 2 * static_cast<std::size_t>(n) + side.component;
    p.displacement += u[d] / static_cast<double>(side.nodes.size());
    p.force += f_int[d];
  }
  return p;
}

std::vector<std::pair<std::string, io::Summary::Value>>
curve_quantities(const CaseSpec& spec, const mesh::Mesh& mesh,
                 const std::vector<io::CurvePoint>& curve) {
  if (curve.empty()) return {};
  const io::CurveStats c = io::curve_stats(curve); // one definition for both solvers
  std::vector<std::pair<std::string, io::Summary::Value>> q = {
      {"curve_points", static_cast<long>(curve.size())},
      {"peak_force", c.peak_force},
      {"displacement_at_peak", c.displacement_at_peak}};
  const double length = curve_side(spec, mesh).length;
  if (length > 0.0)
    q.emplace_back("peak_stress", c.peak_force / (length * spec.geometry.thickness));
  q.insert(q.end(), {{"peak_step", curve[c.peak_index].step},
                     {"elastic_stiffness", c.elastic_stiffness},
                     {"snap_back_ratio", c.snap_back_ratio},
                     {"final_force_ratio", c.final_force_ratio},
                     {"final_displacement_ratio", c.final_displacement_ratio}});
  return q;
}

namespace {
void write_state(std::ostream& os, const StressState& s) {
  os << ',' << s.sxx << ',' << s.syy << ',' << s.sxy << ',' << s.szz << ',' << s.s1 << ',' << s.s2;
}
} // namespace

void write_field_csv(const std::string& path, const mesh::Mesh& mesh, const std::vector<double>& u,
                     const std::vector<StressState>& particle, const std::vector<Column>& extra) {
  io::AtomicFile csv(path);
  std::ostream& os = csv.stream();
  os.precision(17);
  os << "particle,x,y,ux,uy";
  for (const Column& c : extra)
    os << ',' << c.name;
  os << ",node_tag," << kStressColumns << '\n';
  for (int i = 0; i < mesh.n_points(); ++i) {
    const long long tag = node_tag(mesh, i);
    os << i << ',' << mesh.points[i].x << ',' << mesh.points[i].y << ',' << u[2 * i] << ','
       << u[2 * i + 1];
    for (const Column& c : extra)
      os << ',' << c.values[i];
    os << ',' << tag;
    write_state(os, particle[i]);
    os << '\n';
  }
  csv.commit();
}

void write_triangles_csv(const std::string& path, const mesh::Mesh& mesh,
                         const std::vector<StressState>& triangle) {
  io::AtomicFile csv(path);
  std::ostream& os = csv.stream();
  os.precision(17);
  os << "triangle,a,b,c,region,x,y," << kStressColumns << '\n';
  for (int t = 0; t < mesh.n_triangles(); ++t) {
    const std::array<int, 3>& tri = mesh.triangles[t];
    double x = 0.0, y = 0.0;
    for (int p : tri)
      x += mesh.points[p].x / 3.0, y += mesh.points[p].y / 3.0;
    os << t << ',' << tri[0] << ',' << tri[1] << ',' << tri[2] << ','
       << (mesh.region.empty() ? 0 : mesh.region[t]) << ',' << x << ',' << y;
    write_state(os, triangle[t]);
    os << '\n';
  }
  csv.commit();
}

std::vector<Column> stress_fields(const std::vector<StressState>& s, const std::string& prefix) {
  std::vector<Column> out;
  for (const std::string& n : stress_names())
    out.push_back({prefix + n, {}});
  for (Column& c : out)
    c.values.reserve(s.size());
  for (const StressState& q : s) {
    const double v[6] = {q.sxx, q.syy, q.sxy, q.szz, q.s1, q.s2};
    for (int i = 0; i < 6; ++i)
      out[i].values.push_back(v[i]);
  }
  return out;
}

} // namespace psm::cases
