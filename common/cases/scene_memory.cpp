// The memory a run needs, estimated before the mesh is made, against solver.memory_limit.
#include "common/cases/scene.h"
#include "common/cases/schema.h"

#include <cstdio>
#include <fstream>
#include <string>

namespace psm::cases {

namespace {

// Peak resident memory of a static elastic run, the larger of psm and psm_fem: a slope per
// particle and the programs themselves (deal.II, MPI), measured on five-distributions (see the
// commit that set them). Explicit runs need less.
constexpr double kBytesPerParticle = 5000.0;
constexpr double kBaseBytes = 250e6;

double physical_memory() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  double kib = 0.0;
  while (in >> key >> kib) {
    if (key == "MemTotal:") return kib * 1024.0;
    in.ignore(256, '\n');
  }
  return 8e9; // not Linux: assume 8 GB
}

std::string gb(double bytes) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g GB", bytes / 1e9);
  return buf;
}

} // namespace

double estimated_particles(const mesh::Domain& domain, double spacing) {
  return domain.area() / (0.8 * spacing * spacing) + domain.perimeter() / spacing;
}

double estimated_bytes(double n_particles) {
  return kBaseBytes + kBytesPerParticle * n_particles;
}

double memory_limit(const CaseSpec& spec) {
  return spec.solver.memory_limit > 0 ? spec.solver.memory_limit : 0.5 * physical_memory();
}

void check_memory(const CaseSpec& spec, double n_particles) {
  const double need = estimated_bytes(n_particles), limit = memory_limit(spec);
  if (need <= limit) return;
  char n[32];
  std::snprintf(n, sizeof n, "%.3g", n_particles);
  const bool gmsh = spec.geometry.kind == Geometry::Kind::gmsh;
  throw CaseError(spec.file, gmsh ? "geometry.mesh_file" : "particles.spacing",
                  gmsh ? spec.geometry.mesh_file : schema::format_double(spec.particles.spacing),
                  std::string("about ") + n + " particles, an estimated " + gb(need) +
                      " of memory, above solver.memory_limit = " + gb(limit) +
                      (spec.solver.memory_limit > 0 ? "" : " (half the physical memory)") +
                      ": use a larger spacing, or raise solver.memory_limit [bytes]");
}

} // namespace psm::cases
