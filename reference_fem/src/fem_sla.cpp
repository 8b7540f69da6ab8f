// Rankine brittle failure by sequentially linear analysis (Rots, Belletti and Invernizzi 2008):
// each event solves the secant (linear) problem for the reference loading, scales it so that the
// most critical triangle just reaches its current strength, records that point of the curve,
// and lowers that triangle's crack-normal stiffness by one tooth of a saw-tooth softening law.
// No iteration, no load step: the curve follows snap-back as it comes.
#include "common/model/events.h"
#include "reference_fem/src/fem_problem_impl.h"

#include <cmath>
#include <limits>
#include <numbers>

namespace psm::fem {

namespace {

/// D with zero traction (normal and shear) across a crack of normal n: the static condensation
/// D_open = D - D P (P^T D P)^-1 P^T D, P = [n(x)n, sym(n(x)t)] in Voigt form.
Mat4 open_crack(const Mat4& d, double nx, double ny) {
  const Vec4 pn = {nx * nx, ny * ny, 0.0, 2 * nx * ny};
  const Vec4 pt = {-nx * ny, nx * ny, 0.0, nx * nx - ny * ny};
  const auto dv = [&](const Vec4& p) {
    Vec4 r{};
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j)
        r[i] += d[i][j] * p[j];
    return r;
  };
  const Vec4 dn = dv(pn), dt = dv(pt);
  const auto dot = [](const Vec4& a, const Vec4& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
  };
  const double a = dot(pn, dn), b = dot(pn, dt), c = dot(pt, dt), det = a * c - b * b;
  const double i00 = c / det, i01 = -b / det, i11 = a / det; // (P^T D P)^-1
  Mat4 out = d;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      out[i][j] -= dn[i] * (i00 * dn[j] + i01 * dt[j]) + dt[i] * (i01 * dn[j] + i11 * dt[j]);
  return out;
}

struct Crack {
  int teeth = 0; ///< 0: intact
  double nx = 1.0, ny = 0.0;
  double strength = 0.0; ///< current crack-normal strength [Pa]
  Mat4 d_open{};
};

} // namespace

void FemProblem::Impl::run_rankine_sla() {
  const model::Material& m = spec.material;
  const double sigma_t = m.tensile_strength;
  if (!(sigma_t > 0.0))
    throw cases::CaseError(spec.file, "material.tensile_strength", std::to_string(sigma_t),
                           "must be > 0 for the Rankine model");
  const long n_teeth = spec.fem.sla_teeth;
  const double e_n = m.plane_state == model::PlaneState::plane_strain
                         ? m.youngs_modulus / (1 - m.poissons_ratio * m.poissons_ratio)
                         : m.youngs_modulus; // crack-normal modulus (uniaxial strain in z)
  constexpr double kResidual = 1e-6;         // stiffness left in an open crack: keeps K regular
  const std::size_t n_cells = cells.size();
  std::vector<Crack> crack(n_cells);
  std::vector<Mat4> secant(n_cells, elastic_d);
  const std::vector<Vec4> zero(n_cells, Vec4{});
  const double duration = spec.loading.duration > 0.0 ? spec.loading.duration : 1.0;
  const auto reference = prescribed_at(duration);

  // The strength of tooth k of the saw-tooth law on the linear softening line of the crack band
  // (Bazant and Oh): eps_0 = sigma_t / E, eps_u = 2 G_ft / (sigma_t h), h = sqrt(2 A).
  const auto tooth_strength = [&](const CellData& c, long k) {
    if (k >= n_teeth) return 0.0;
    const double eps0 = sigma_t / e_n;
    const double eps_u = 2.0 * m.tensile_fracture_energy / (sigma_t * std::sqrt(2.0 * c.area));
    if (!(eps_u > eps0)) return 0.0; // G_ft = 0 (or a band too wide): brittle drop
    const double r = 1.0 - static_cast<double>(k) / static_cast<double>(n_teeth);
    const double eps = sigma_t * eps_u / ((eps_u - eps0) * e_n * r + sigma_t); // on the line
    return e_n * r * eps;
  };

  curve.clear();
  dealii::Vector<double> u_ref, f_int;
  std::vector<Vec4> s_ref(n_cells);
  std::vector<double> factor(n_cells);
  long events = 0, n_cracked_now = 0;
  double peak = 0.0, last_scale = 0.0;
  bool stopped_after_drop = false, reached_end = false;
  if (!curve_dofs().empty()) // the origin: no load, no reaction
    curve.push_back({0, 0.0, 0.0, 0.0, 0, std::vector<double>(reaction_groups.size(), 0.0)});
  while (events < spec.fem.sla_max_events) {
    assemble_system(secant, zero);
    system_rhs = f_ext;
    solve(reference, u_ref);
    for (std::size_t c = 0; c < n_cells; ++c)
      s_ref[c] = stress_of(secant[c], cell_strain(cells[c], u_ref));
    // The critical triangle: the smallest load factor that brings a triangle to its strength.
    for (std::size_t c = 0; c < n_cells; ++c) {
      const Vec4& s = s_ref[c];
      double demand = 0.0, strength = 0.0;
      if (crack[c].teeth == 0) {
        const double mid = 0.5 * (s[0] + s[1]);
        demand = mid + std::hypot(0.5 * (s[0] - s[1]), s[3]); // Eq. sigma_1 (Rankine)
        strength = sigma_t;
      } else if (crack[c].teeth < n_teeth) {
        const double nx = crack[c].nx, ny = crack[c].ny;
        demand = nx * nx * s[0] + ny * ny * s[1] + 2 * nx * ny * s[3]; // sigma_nn
        strength = crack[c].strength;
      }
      factor[c] = demand > 0.0 ? strength / demand : std::numeric_limits<double>::infinity();
    }
    // Ties (a uniform stress: every triangle at once) are decided by the rule of
    // docs/failure.md, not by round-off: the lowest index within a relative 1e-9 of the smallest.
    const std::size_t critical = model::critical_event(factor);
    const double scale = critical < n_cells ? factor[critical] : 0.0;
    internal_forces(s_ref, f_int);
    if (critical == n_cells || scale > 1.0) { // nothing left to crack before the end
      reached_end = critical == n_cells ? false : true;
      last_scale = critical == n_cells ? last_scale : 1.0;
      if (critical != n_cells && !curve_dofs().empty()) {
        dealii::Vector<double> u = u_ref, f = f_int;
        curve.push_back(curve_point(events + 1, duration, u, f, n_cracked_now));
      }
      break;
    }
    ++events;
    last_scale = scale;
    dealii::Vector<double> u = u_ref, f = f_int;
    u *= scale;
    f *= scale;
    if (!curve_dofs().empty()) {
      curve.push_back(curve_point(events, scale * duration, u, f, n_cracked_now));
      const double fa = std::abs(curve.back().force);
      peak = std::max(peak, fa);
      if (spec.loading.stop_after_drop > 0.0 && fa < spec.loading.stop_after_drop * peak) {
        stopped_after_drop = true;
        solution = u;
        break;
      }
    }
    solution = u;
    if (events == 1) { // where the first crack starts (the peak's location)
      double cx = 0.0, cy = 0.0;
      for (int v : mesh.triangles[critical])
        cx += mesh.points[v].x / 3, cy += mesh.points[v].y / 3;
      summary.set("first_crack_x", cx);
      summary.set("first_crack_y", cy);
    }
    // Damage the critical triangle by one tooth (G_ft = 0: straight to the open crack).
    Crack& k = crack[critical];
    if (k.teeth == 0) {
      ++n_cracked_now;
      const Vec4& s = s_ref[critical];
      const double theta = 0.5 * std::atan2(2 * s[3], s[0] - s[1]); // direction of sigma_1
      k.nx = std::cos(theta);
      k.ny = std::sin(theta);
      k.d_open = open_crack(elastic_d, k.nx, k.ny);
    }
    ++k.teeth;
    k.strength = tooth_strength(cells[critical], k.teeth);
    if (k.strength <= 0.0) k.teeth = static_cast<int>(n_teeth);
    const double r = k.teeth >= n_teeth
                         ? kResidual
                         : 1.0 - static_cast<double>(k.teeth) / static_cast<double>(n_teeth);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) // Eq. D_k = D_open + r_k (D - D_open)
        secant[critical][i][j] = k.d_open[i][j] + r * (elastic_d[i][j] - k.d_open[i][j]);
  }
  if (solution.size() != dof_handler.n_dofs()) solution.reinit(dof_handler.n_dofs());
  cell_stress.assign(n_cells, Vec4{});
  cell_state.assign(n_cells, 0.0);
  long n_cracked = 0, n_open = 0;
  for (std::size_t c = 0; c < n_cells; ++c) {
    cell_stress[c] = stress_of(secant[c], cell_strain(cells[c], solution));
    if (crack[c].teeth > 0) cell_state[c] = crack[c].teeth >= n_teeth ? 1.0 : 0.5, ++n_cracked;
    if (crack[c].teeth >= n_teeth) ++n_open;
  }
  nodal_from(solution);
  record_peak();
  summary.set("method", std::string("sequentially-linear"));
  summary.set("failure_model", std::string("rankine"));
  summary.set("sla_events", events);
  summary.set("sla_teeth", n_teeth);
  summary.set("sla_last_load_factor", last_scale);
  summary.set("n_cracked_triangles", n_cracked);
  summary.set("n_open_cracks", n_open);
  summary.set("stopped_after_drop", stopped_after_drop);
  summary.set("reached_end_of_loading", reached_end);
}

} // namespace psm::fem
