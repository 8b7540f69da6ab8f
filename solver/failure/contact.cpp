#include "solver/failure/contact.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace psm::solver {

void ContactSet::add_particle(int p, double radius) {
  particles_.push_back(p);
  radius_.push_back(radius);
  u_last_.push_back(NAN); // set at the first evaluation
  u_last_.push_back(NAN);
}

void ContactSet::add_forces(const std::vector<mesh::Point>& x0, const double* u, double* f) {
  const int n = n_particles();
  if (n < 2) return;
  double r_max = 0.0;
  for (double r : radius_)
    r_max = std::max(r_max, r);
  const double cell = 2.0 * r_max;
  struct Entry {
    std::int64_t key;
    int k; // index into particles_
  };
  std::vector<Entry> grid(n);
  std::vector<double> px(n), py(n);
  auto key_of = [](std::int64_t ix, std::int64_t iy) { return (ix << 32) ^ (iy & 0xffffffff); };
  std::vector<std::int64_t> cx(n), cy(n);
  for (int k = 0; k < n; ++k) {
    const int p = particles_[k];
    px[k] = x0[p].x + u[2 * p];
    py[k] = x0[p].y + u[2 * p + 1];
    cx[k] = static_cast<std::int64_t>(std::floor(px[k] / cell));
    cy[k] = static_cast<std::int64_t>(std::floor(py[k] / cell));
    grid[k] = {key_of(cx[k], cy[k]), k};
  }
  std::sort(grid.begin(), grid.end(), [](const Entry& a, const Entry& b) {
    return a.key != b.key ? a.key < b.key : a.k < b.k;
  });
  std::map<std::pair<int, int>, double> touching;
  for (int k = 0; k < n; ++k) {
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const std::int64_t key = key_of(cx[k] + dx, cy[k] + dy);
        auto it = std::lower_bound(grid.begin(), grid.end(), key,
                                   [](const Entry& e, std::int64_t v) { return e.key < v; });
        for (; it != grid.end() && it->key == key; ++it) {
          const int l = it->k;
          if (particles_[l] <= particles_[k]) continue; // each pair once, i < j
          const int i = particles_[k], j = particles_[l];
          if (excluded_ && excluded_(i, j)) continue;
          const double rx = px[l] - px[k], ry = py[l] - py[k];
          const double dist = std::hypot(rx, ry);
          const double overlap = radius_[k] + radius_[l] - dist;
          if (overlap <= 0.0 || dist <= 0.0) continue;
          const double nx = rx / dist, ny = ry / dist, tx = -ny, ty = nx;
          const double fn = p_.kn * overlap; // normal penalty
          double fs = 0.0;
          const auto old = shear_.find({i, j});
          if (old != shear_.end()) fs = old->second;
          if (std::isfinite(u_last_[2 * k]) && std::isfinite(u_last_[2 * l])) {
            const double dsx = (u[2 * j] - u_last_[2 * l]) - (u[2 * i] - u_last_[2 * k]);
            const double dsy =
                (u[2 * j + 1] - u_last_[2 * l + 1]) - (u[2 * i + 1] - u_last_[2 * k + 1]);
            fs += p_.ks * (dsx * tx + dsy * ty); // incremental tangential spring
          }
          const double cap = fn * p_.tan_friction; // Coulomb friction
          if (std::abs(fs) > cap) fs = std::copysign(cap, fs);
          touching[{i, j}] = fs;
          // Restoring force on j: fn n - fs t; on i its opposite. f = dPi/du is its negative.
          const double rjx = fn * nx - fs * tx, rjy = fn * ny - fs * ty;
          f[2 * j] -= rjx, f[2 * j + 1] -= rjy;
          f[2 * i] += rjx, f[2 * i + 1] += rjy;
        }
      }
  }
  shear_.swap(touching);
  for (int k = 0; k < n; ++k) {
    u_last_[2 * k] = u[2 * particles_[k]];
    u_last_[2 * k + 1] = u[2 * particles_[k] + 1];
  }
}

} // namespace psm::solver
