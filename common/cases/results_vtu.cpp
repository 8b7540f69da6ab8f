#include "common/cases/results_vtu.h"

#include <stdexcept>

namespace psm::cases {

long long node_tag(const mesh::Mesh& mesh, int particle) {
  return static_cast<std::size_t>(particle) < mesh.node_tag.size() ? mesh.node_tag[particle]
                                                                   : particle;
}

void write_results_vtu(const std::string& path, const mesh::Mesh& mesh,
                       std::vector<mesh::Field> point_fields, std::vector<mesh::Field> cell_fields,
                       const std::vector<StressState>& triangle,
                       const std::vector<StressState>& particle) {
  if (triangle.size() != mesh.triangles.size() || particle.size() != mesh.points.size())
    throw std::invalid_argument("write_results_vtu: " + std::to_string(triangle.size()) +
                                " triangle and " + std::to_string(particle.size()) +
                                " particle stresses for a mesh of " +
                                std::to_string(mesh.triangles.size()) + " triangles and " +
                                std::to_string(mesh.points.size()) + " particles");
  std::vector<double> tag(mesh.points.size());
  for (int i = 0; i < mesh.n_points(); ++i)
    tag[i] = static_cast<double>(node_tag(mesh, i));
  point_fields.push_back({"node_tag", 1, std::move(tag)});
  for (Column& c : stress_fields(particle, "particle_"))
    point_fields.push_back({c.name, 1, std::move(c.values)});
  for (Column& c : stress_fields(triangle, ""))
    cell_fields.push_back({c.name, 1, std::move(c.values)});
  mesh::write_vtu(path, mesh, point_fields, cell_fields);
}

} // namespace psm::cases
