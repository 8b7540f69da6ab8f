#include "solver/failure/failure_model.h"

#include <cmath>

namespace psm::solver {

namespace {
bool is_cst_exact(StiffnessSource source) {
  return source.cst_oracle || source.calibration == Calibration::exact;
}

/// The force pass writes the intact triangles' stresses for the check: the particle-stress
/// criterion on triangle stresses that are the cst kernel's own D B u.
bool emits_stress(const FailureSettings& s, const SpringModel& elastic, StiffnessSource source) {
  return s.criterion == model::Criterion::particle_stress &&
         s.particle_stress != model::ParticleStress::eq28 && elastic.kernel() == ForceKernel::cst &&
         is_cst_exact(source);
}
} // namespace

FailureModel::FailureModel(const mesh::Mesh& mesh, const model::Material& material,
                           double thickness, StiffnessSource source, ForceKernel kernel,
                           FailureSettings settings)
    : elastic_(mesh, material, thickness, source, kernel, ForceSchedule::gather),
      settings_(settings), topology_(mesh, thickness), state_(topology_, elastic_),
      pairs_(topology_, settings_),
      stresses_(topology_, state_, pairs_, elastic_.elasticity(), is_cst_exact(source), settings_),
      check_(topology_, state_, stresses_, settings_, elastic_.use_threads(),
             emits_stress(settings_, elastic_, source)) {
  const Elasticity& d = elastic_.elasticity();
  contacts_.set_parameters({d.d11 * thickness / std::sqrt(3.0), d.d33 * thickness / std::sqrt(3.0),
                            std::tan(settings_.strength.sliding_friction)});
  contacts_.set_exclusion([this](int p, int q) { return topology_.find_edge(p, q) >= 0; });
}

void FailureModel::break_edge(int e, FailureMode mode) {
  if (!state_.mark_broken(e, mode)) return;
  const Edge& ed = topology_.edge(e);
  const Elasticity& d = elastic_.elasticity();
  pairs_.add(e, d.d11 * ed.contact_area / ed.length, d.d33 * ed.contact_area / ed.length);
  for (int k = 0; k < 2; ++k) {
    const int t = ed.tri[k];
    if (t < 0) continue;
    if (state_.damage_triangle(t)) elastic_.deactivate_triangle(t); // leaves the fast path
  }
  stresses_.resize_damaged(state_.n_damaged());
  for (int p : {ed.a, ed.b})
    if (state_.lose_edge(p)) contacts_.add_particle(p, topology_.radius(p));
}

int FailureModel::break_all(const FailingEdges& failing) {
  for (const auto& [e, m] : failing)
    break_edge(e, m);
  return static_cast<int>(failing.size());
}

int FailureModel::update_failure(const double* u) {
  if (!settings_.enabled) return 0;
  check_.failing_edges(u, failing_);
  return break_all(failing_);
}

void FailureModel::find_failing_after_forces(const double* u) {
  if (!settings_.fused || (settings_.criterion == model::Criterion::particle_stress &&
                           settings_.particle_stress == model::ParticleStress::eq28))
    check_.failing_edges(u, failing_);
  else
    check_.failing_edges_after_forces(u, failing_);
}

int FailureModel::update_failure_after_forces(const double* u) {
  if (!settings_.enabled) return 0;
  find_failing_after_forces(u);
  return break_all(failing_);
}

int FailureModel::break_most_critical_after_forces(const double* u) {
  if (!settings_.enabled) return 0;
  find_failing_after_forces(u);
  if (failing_.empty()) return 0;
  std::size_t pick = 0;
  if (failing_.size() > 1) {
    const std::vector<CriticalFactor> all = check_.edge_factors(u);
    std::vector<CriticalFactor> of_failing(failing_.size());
    for (std::size_t k = 0; k < failing_.size(); ++k)
      of_failing[k] = all[failing_[k].first];
    pick = critical_edge(of_failing); // failing_ is in edge order: ties go to the lowest
    if (pick == of_failing.size()) pick = 0;
  }
  break_edge(failing_[pick].first, failing_[pick].second);
  return 1;
}

void FailureModel::triangle_forces(int t, const double* u, double fe[6]) const {
  const std::array<int, 3>& tri = topology_.triangle(t);
  Vector6 ue;
  for (int c = 0; c < 3; ++c)
    ue[2 * c] = u[2 * tri[c]], ue[2 * c + 1] = u[2 * tri[c] + 1];
  const Vector6 k_u = state_.damaged_stiffness(t) * ue; // what is left of the triangle (Fig. 7)
  stresses_.keep_damaged_forces(t, k_u);                // for the check after this pass
  for (int i = 0; i < 6; ++i)
    fe[i] = k_u[i];
  for (int i = 0; i < 3; ++i) { // edge i joins corners i and i + 1
    const int e = topology_.triangle_edges(t)[i];
    const Edge& ed = topology_.edge(e);
    if (!state_.is_broken(e) || ed.tri[0] != t) continue; // intact, or the other triangle's pair
    const CoulombForces c = pairs_.advance(pairs_.of_edge(e), u);
    // Restoring force on b: fn e - fs t with t = (-ey, ex) (Eq. 33); f = dPi/du is its negative.
    const double rx = c.fn * ed.ex + c.fs * ed.ey, ry = c.fn * ed.ey - c.fs * ed.ex;
    const int ca = tri[i] == ed.a ? i : (i + 1) % 3, cb = tri[i] == ed.a ? (i + 1) % 3 : i;
    fe[2 * cb] -= rx, fe[2 * cb + 1] -= ry;
    fe[2 * ca] += rx, fe[2 * ca + 1] += ry;
  }
}

void FailureModel::stresses_written(int t0, int t1, const double* ts) const {
  check_.screen_block(t0, t1, ts);
}

void FailureModel::corner_forces_team(const double* u) const {
  elastic_.corner_forces_team(u, *this, check_.force_pass_stresses());
}

void FailureModel::internal_forces_team(const double* u, double* f) const {
  corner_forces_team(u); // ends with the implicit barrier of its loop
  const CornerForces c = corner_forces();
  const int n_nodes = n_dofs() / 2;
#pragma omp for schedule(static)
  for (int i = 0; i < n_nodes; ++i)
    gather_corner_forces(c, i, f[2 * i], f[2 * i + 1]);
  if (contacts_.n_particles() > 1) {
    // Serial, in a fixed order: the same bits for any thread count.
#pragma omp single
    contacts_.add_forces(topology_.x0(), u, f);
  }
}

} // namespace psm::solver
