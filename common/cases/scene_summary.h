#pragma once
// The scene's keys of a run's summary, the same for every solver (docs/solver-contract.md):
// distribution, the scene quantities (spacing or mean_edge_length, point_load_distance), seed,
// plane_state and the mesh's size and quality.
#include "common/cases/case_spec.h"
#include "common/io/summary.h"
#include "common/mesh/mesh.h"

#include <string>

namespace psm::cases {

/// Sets those keys in s; distribution as given (a solver may name its own, e.g. "given").
void set_scene_summary(io::Summary& s, const CaseSpec& spec, const mesh::Mesh& mesh,
                       const mesh::MeshQuality& q, const std::string& distribution);
/// The distribution key of a case: "gmsh" for a Gmsh mesh, else particles.distribution.
std::string distribution_name(const CaseSpec& spec);

} // namespace psm::cases
