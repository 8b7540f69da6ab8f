#pragma once
// Portable random numbers for the particle distributions: xoshiro256** seeded by splitmix64.
// Only integer operations, one exact multiplication and IEEE +,*,/,sqrt are used, so the same seed
// gives the same sequence (and the same particles) on every machine and compiler. std::
// distributions are deliberately not used: their algorithms are implementation-defined.
#include <cmath>
#include <cstdint>

namespace psm::mesh {

class Rng {
public:
  explicit Rng(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (auto& s : s_)
      s = splitmix64(x);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  /// Uniform in [0, 1): the top 53 bits, scaled exactly.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  /// Uniform integer in [0, n), 0 < n < 2^53 (exact: u * n is rounded down, never reaches n).
  std::uint64_t below(std::uint64_t n) {
    const auto k = static_cast<std::uint64_t>(uniform() * static_cast<double>(n));
    return k < n ? k : n - 1;
  }

  /// A uniformly distributed unit vector, by rejection in the square [-1, 1]^2: no sin/cos,
  /// whose last bit differs between math libraries.
  void unit_vector(double& ux, double& uy) {
    for (;;) {
      const double a = 2.0 * uniform() - 1.0;
      const double b = 2.0 * uniform() - 1.0;
      const double r2 = a * a + b * b;
      if (r2 > 1.0 || r2 < 1e-12) continue;
      const double r = std::sqrt(r2);
      ux = a / r;
      uy = b / r;
      return;
    }
  }

private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t s_[4];
};

} // namespace psm::mesh
