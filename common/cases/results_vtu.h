#pragma once
// mesh.vtu of a run, the same fields in every solver (docs/results.md): the solver's own point
// and cell fields, then the point data `node_tag` (the input mesh's node tag, as in field.csv)
// and `particle_sxx` ... `particle_s2` (the particle stresses), and the cell data `sxx` ... `s2`
// (the triangle stresses). Kept apart from results.h so that the VTU writer's users alone
// depend on common/mesh/io.h.
#include "common/cases/results.h"
#include "common/mesh/io.h"

#include <string>
#include <vector>

namespace psm::cases {

/// The node tag of each particle: the input mesh's (a Gmsh file's) or, for a generated mesh, the
/// particle's index before renumbering (field.csv's `node_tag`).
long long node_tag(const mesh::Mesh& mesh, int particle);

/// Writes `path` atomically (mesh::write_vtu). triangle: one state per triangle; particle: one
/// per particle. Throws std::invalid_argument for another number of states.
void write_results_vtu(const std::string& path, const mesh::Mesh& mesh,
                       std::vector<mesh::Field> point_fields, std::vector<mesh::Field> cell_fields,
                       const std::vector<StressState>& triangle,
                       const std::vector<StressState>& particle);

} // namespace psm::cases
