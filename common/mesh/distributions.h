#pragma once
// The five particle distributions (docs/cases.md, "D1-D5"), each a registry entry.
#include "common/mesh/mesh.h"

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace psm::mesh {

enum class Distribution { hex, grid, mesh, packed, jitter };

struct DistributionInfo {
  Distribution id;
  std::string_view name;  ///< the name used in case files
  std::string_view label; ///< D1 ... D5
  std::string_view help;
  bool random; ///< does it use the seed?
};
const std::vector<DistributionInfo>& distribution_registry();
std::optional<Distribution> find_distribution(std::string_view name);
const DistributionInfo& info(Distribution d);
std::vector<std::string> distribution_names();

struct ParticleOptions {
  Distribution distribution = Distribution::hex;
  double spacing = 0.005; ///< h [m]
  std::uint64_t seed = 1;
  Renumbering renumbering = Renumbering::hilbert;
};

/// Particles of the chosen distribution on the domain, boundary particles on the boundary,
/// triangulated (constrained Delaunay, CGAL; D3 by CGAL's Delaunay refinement), validated,
/// oriented counter-clockwise, and renumbered. The same options give the same mesh bit for bit
/// on every machine (own portable random generator, no std:: distributions).
Mesh generate(const Domain& domain, const ParticleOptions& options);

} // namespace psm::mesh
