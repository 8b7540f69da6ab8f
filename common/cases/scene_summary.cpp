#include "common/cases/scene_summary.h"

#include "common/cases/scene.h"

namespace psm::cases {

std::string distribution_name(const CaseSpec& spec) {
  return spec.geometry.kind == Geometry::Kind::gmsh ? std::string("gmsh")
                                                    : spec.particles.distribution;
}

void set_scene_summary(io::Summary& s, const CaseSpec& spec, const mesh::Mesh& mesh,
                       const mesh::MeshQuality& q, const std::string& distribution) {
  s.set("distribution", distribution);
  for (const auto& [key, value] : scene_quantities(spec, mesh))
    s.set(key, value);
  s.set("seed", static_cast<long>(spec.particles.seed));
  s.set("plane_state", to_string(spec.material.plane_state));
  s.set("n_particles", static_cast<long>(q.n_points));
  s.set("n_triangles", static_cast<long>(q.n_triangles));
  s.set("min_angle_deg", q.min_angle_deg);
  s.set("max_angle_deg", q.max_angle_deg);
  s.set("obtuse_fraction", q.obtuse_fraction);
}

} // namespace psm::cases
