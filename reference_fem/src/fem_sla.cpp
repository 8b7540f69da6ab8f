// Rankine brittle failure by sequentially linear analysis (Rots, Belletti and Invernizzi 2008):
// each event solves the secant (linear) problem for the reference loading, scales it so that the
// most critical triangle just reaches its current strength, records that point of the curve,
// and lowers that triangle's crack-normal stiffness by one tooth of a saw-tooth softening law.
// No iteration, no load step: the curve follows snap-back as it comes.
#include "common/model/events.h"
#include "reference_fem/src/fem_problem_impl.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

namespace psm::reference_fem {

using dealii::types::global_dof_index;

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

/// One sequentially linear run on a FemProblem's discretization, in stages: solve_reference
/// (the secant problem for the reference loading), critical_triangle (the smallest load
/// factor), record_curve_point, crack (one tooth of the saw-tooth law), write_summary.
class FemProblem::Impl::RankineSlaRun {
public:
  explicit RankineSlaRun(FemProblem::Impl& p)
      : p_(p), spec_(p.input.spec), m_(spec_.material), sigma_t_(checked_strength(spec_)),
        n_teeth_(spec_.fem.sla_teeth),
        e_n_(m_.plane_state == model::PlaneState::plane_strain
                 ? m_.youngs_modulus / (1 - m_.poissons_ratio * m_.poissons_ratio)
                 : m_.youngs_modulus), // crack-normal modulus (uniaxial strain in z)
        n_cells_(p.disc.cells.size()), crack_(n_cells_), secant_(n_cells_, p.mat.elastic_d),
        zero_(n_cells_, Vec4{}),
        duration_(spec_.loading.duration > 0.0 ? spec_.loading.duration : 1.0),
        reference_(p.prescribed_at(duration_)), s_ref_(n_cells_), factor_(n_cells_) {}

  void run() {
    p_.out.curve.clear();
    if (!p_.curve_dofs().empty()) // the origin: no load, no reaction
      p_.out.curve.push_back(
          {0, 0.0, 0.0, 0.0, 0, std::vector<double>(p_.disc.reaction_groups.size(), 0.0)});
    while (events_ < spec_.fem.sla_max_events) {
      solve_reference();
      const std::size_t critical = critical_triangle();
      const double scale = critical < n_cells_ ? factor_[critical] : 0.0;
      p_.internal_forces(s_ref_, f_int_);
      if (critical == n_cells_ || scale > 1.0) { // nothing left to crack before the end
        reached_end_ = critical == n_cells_ ? false : true;
        last_scale_ = critical == n_cells_ ? last_scale_ : 1.0;
        if (critical != n_cells_ && !p_.curve_dofs().empty()) {
          dealii::Vector<double> u = u_ref_, f = f_int_;
          p_.out.curve.push_back(p_.curve_point(events_ + 1, duration_, u, f, n_cracked_now_));
        }
        break;
      }
      ++events_;
      last_scale_ = scale;
      dealii::Vector<double> u = u_ref_, f = f_int_;
      u *= scale;
      f *= scale;
      const bool stop = record_curve_point(scale, u, f);
      p_.sys.solution = u;
      if (stop) break;
      if (events_ == 1) record_first_crack(critical);
      crack(critical);
    }
    write_summary();
  }

private:
  static double checked_strength(const cases::CaseSpec& spec) {
    const double sigma_t = spec.material.tensile_strength;
    if (!(sigma_t > 0.0))
      throw cases::CaseError(spec.file, "material.tensile_strength", std::to_string(sigma_t),
                             "must be > 0 for the Rankine model");
    return sigma_t;
  }

  /// The strength of tooth k of the saw-tooth law on the linear softening line of the crack
  /// band (Bazant and Oh): eps_0 = sigma_t / E, eps_u = 2 G_ft / (sigma_t h), h = sqrt(2 A).
  double tooth_strength(const CellData& c, long k) const {
    if (k >= n_teeth_) return 0.0;
    const double eps0 = sigma_t_ / e_n_;
    const double eps_u = 2.0 * m_.tensile_fracture_energy / (sigma_t_ * std::sqrt(2.0 * c.area));
    if (!(eps_u > eps0)) return 0.0; // G_ft = 0 (or a band too wide): brittle drop
    const double r = 1.0 - static_cast<double>(k) / static_cast<double>(n_teeth_);
    const double eps = sigma_t_ * eps_u / ((eps_u - eps0) * e_n_ * r + sigma_t_); // on the line
    return e_n_ * r * eps;
  }

  /// The secant (linear) problem for the reference loading: u_ref and each cell's stress.
  void solve_reference() {
    p_.assemble_system(secant_, zero_);
    p_.sys.rhs = p_.sys.f_ext;
    p_.solve(reference_, u_ref_);
    for (std::size_t c = 0; c < n_cells_; ++c)
      s_ref_[c] = stress_of(secant_[c], p_.cell_strain(p_.disc.cells[c], u_ref_));
  }

  /// The critical triangle: the smallest load factor that brings a triangle to its strength
  /// (n_cells where none can crack).
  std::size_t critical_triangle() {
    for (std::size_t c = 0; c < n_cells_; ++c) {
      const Vec4& s = s_ref_[c];
      double demand = 0.0, strength = 0.0;
      if (crack_[c].teeth == 0) {
        const double mid = 0.5 * (s[0] + s[1]);
        demand = mid + std::hypot(0.5 * (s[0] - s[1]), s[3]); // Eq. sigma_1 (Rankine)
        strength = sigma_t_;
      } else if (crack_[c].teeth < n_teeth_) {
        const double nx = crack_[c].nx, ny = crack_[c].ny;
        demand = nx * nx * s[0] + ny * ny * s[1] + 2 * nx * ny * s[3]; // sigma_nn
        strength = crack_[c].strength;
      }
      factor_[c] = demand > 0.0 ? strength / demand : std::numeric_limits<double>::infinity();
    }
    // Ties (a uniform stress: every triangle at once) are decided by the rule of
    // docs/failure.md, not by round-off: the lowest index within a relative 1e-9 of the smallest.
    return model::critical_event(factor_);
  }

  /// The event's point of the curve (u, f: the reference scaled); true when the run stops after
  /// the drop.
  bool record_curve_point(double scale, const dealii::Vector<double>& u,
                          const dealii::Vector<double>& f) {
    if (p_.curve_dofs().empty()) return false;
    stopped_after_drop_ =
        p_.add_curve_point(p_.curve_point(events_, scale * duration_, u, f, n_cracked_now_), peak_);
    return stopped_after_drop_;
  }

  /// Where the first crack starts (the peak's location).
  void record_first_crack(std::size_t critical) {
    double cx = 0.0, cy = 0.0;
    for (int v : p_.disc.mesh.triangles[critical])
      cx += p_.disc.mesh.points[v].x / 3, cy += p_.disc.mesh.points[v].y / 3;
    p_.out.summary.set("first_crack_x", cx);
    p_.out.summary.set("first_crack_y", cy);
  }

  /// Damages the critical triangle by one tooth (G_ft = 0: straight to the open crack).
  void crack(std::size_t critical) {
    const Mat4& elastic_d = p_.mat.elastic_d;
    Crack& k = crack_[critical];
    if (k.teeth == 0) {
      ++n_cracked_now_;
      const Vec4& s = s_ref_[critical];
      const double theta = 0.5 * std::atan2(2 * s[3], s[0] - s[1]); // direction of sigma_1
      k.nx = std::cos(theta);
      k.ny = std::sin(theta);
      k.d_open = open_crack(elastic_d, k.nx, k.ny);
    }
    ++k.teeth;
    k.strength = tooth_strength(p_.disc.cells[critical], k.teeth);
    if (k.strength <= 0.0) k.teeth = static_cast<int>(n_teeth_);
    const double r = k.teeth >= n_teeth_
                         ? kResidual
                         : 1.0 - static_cast<double>(k.teeth) / static_cast<double>(n_teeth_);
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) // Eq. D_k = D_open + r_k (D - D_open)
        secant_[critical][i][j] = k.d_open[i][j] + r * (elastic_d[i][j] - k.d_open[i][j]);
  }

  /// The final stresses and crack states, the nodal field, the peak and the run's keys.
  void write_summary() {
    dealii::Vector<double>& solution = p_.sys.solution;
    if (solution.size() != p_.disc.dof_handler.n_dofs())
      solution.reinit(p_.disc.dof_handler.n_dofs());
    p_.out.cell_stress.assign(n_cells_, Vec4{});
    p_.out.cell_state.assign(n_cells_, 0.0);
    long n_cracked = 0, n_open = 0;
    for (std::size_t c = 0; c < n_cells_; ++c) {
      p_.out.cell_stress[c] = stress_of(secant_[c], p_.cell_strain(p_.disc.cells[c], solution));
      if (crack_[c].teeth > 0)
        p_.out.cell_state[c] = crack_[c].teeth >= n_teeth_ ? 1.0 : 0.5, ++n_cracked;
      if (crack_[c].teeth >= n_teeth_) ++n_open;
    }
    p_.nodal_from(solution);
    p_.record_peak();
    io::Summary& summary = p_.out.summary;
    summary.set("method", std::string("sequentially-linear"));
    summary.set("failure_model", std::string("rankine"));
    summary.set("sla_events", events_);
    summary.set("sla_teeth", n_teeth_);
    summary.set("sla_last_load_factor", last_scale_);
    summary.set("n_cracked_triangles", n_cracked);
    summary.set("n_open_cracks", n_open);
    summary.set("stopped_after_drop", stopped_after_drop_);
    summary.set("reached_end_of_loading", reached_end_);
  }

  static constexpr double kResidual = 1e-6; // stiffness left in an open crack: keeps K regular
  FemProblem::Impl& p_;
  const cases::CaseSpec& spec_;
  const model::Material& m_;
  const double sigma_t_;
  const long n_teeth_;
  const double e_n_;
  const std::size_t n_cells_;
  std::vector<Crack> crack_;
  std::vector<Mat4> secant_;
  const std::vector<Vec4> zero_;
  const double duration_;
  const std::map<global_dof_index, double> reference_; ///< the prescribed values at the end
  dealii::Vector<double> u_ref_, f_int_;
  std::vector<Vec4> s_ref_;
  std::vector<double> factor_;
  long events_ = 0, n_cracked_now_ = 0;
  double peak_ = 0.0, last_scale_ = 0.0;
  bool stopped_after_drop_ = false, reached_end_ = false;
};

void FemProblem::Impl::run_rankine_sla() {
  RankineSlaRun(*this).run();
}

} // namespace psm::reference_fem
