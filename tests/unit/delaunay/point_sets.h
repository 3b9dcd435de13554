// Point-set generators for Delaunay property tests (shared with tests/exact/delaunay).
// All deterministic: a fixed seed gives the same points on every platform.
#pragma once

#include <cmath>
#include <cstdint>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace tetmesh::testing {

class Random {
 public:
  explicit Random(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
  double normal() {  // Box-Muller
    const double u = 1.0 - uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(6.283185307179586 * v);
  }

 private:
  std::uint64_t state_;
};

inline std::vector<double> uniform_points(std::size_t n, std::uint64_t seed) {
  Random r(seed);
  std::vector<double> p(3 * n);
  for (double& x : p) x = r.uniform();
  return p;
}

// Gaussian blobs of very different sizes: stresses the Hilbert grid and the walk.
inline std::vector<double> clustered_points(std::size_t n, std::uint64_t seed) {
  Random r(seed);
  std::vector<double> p;
  const int clusters = 8;
  for (std::size_t i = 0; i < n; ++i) {
    const int c = static_cast<int>(i % clusters);
    const double sigma = std::pow(10.0, -1 - c % 4);
    const double centre[3] = {0.1 * c, std::sin(c), 0.3 * (c % 3)};
    for (int k = 0; k < 3; ++k) p.push_back(centre[k] + sigma * r.normal());
  }
  return p;
}

// k^3 integer grid: every cube's 8 corners are cospherical.
inline std::vector<double> lattice_points(int k) {
  std::vector<double> p;
  for (int x = 0; x < k; ++x)
    for (int y = 0; y < k; ++y)
      for (int z = 0; z < k; ++z) p.insert(p.end(), {double(x), double(y), double(z)});
  return p;
}

// All integer points on the sphere x^2 + y^2 + z^2 = r2: exactly cospherical.
inline std::vector<double> sphere_points(int r2) {
  std::vector<double> p;
  const int r = static_cast<int>(std::sqrt(static_cast<double>(r2))) + 1;
  for (int x = -r; x <= r; ++x)
    for (int y = -r; y <= r; ++y)
      for (int z = -r; z <= r; ++z)
        if (x * x + y * y + z * z == r2) p.insert(p.end(), {double(x), double(y), double(z)});
  return p;
}

// Unit square in x, y; z within `thickness`: nearly coplanar.
inline std::vector<double> slab_points(std::size_t n, double thickness, std::uint64_t seed) {
  Random r(seed);
  std::vector<double> p;
  for (std::size_t i = 0; i < n; ++i) p.insert(p.end(), {r.uniform(), r.uniform(), thickness * r.uniform()});
  return p;
}

// `distinct` random points, each repeated 1-5 times, in shuffled order.
inline std::vector<double> duplicate_heavy_points(std::size_t distinct, std::uint64_t seed) {
  Random r(seed);
  std::vector<double> base = uniform_points(distinct, seed + 1), p;
  for (std::size_t i = 0; i < distinct; ++i) {
    const int copies = 1 + static_cast<int>(r.next() % 5);
    for (int c = 0; c < copies; ++c) p.insert(p.end(), base.begin() + 3 * i, base.begin() + 3 * i + 3);
  }
  for (std::size_t i = p.size() / 3 - 1; i > 0; --i) {
    const std::size_t j = static_cast<std::size_t>(r.next() % (i + 1));
    for (int k = 0; k < 3; ++k) std::swap(p[3 * i + k], p[3 * j + k]);
  }
  return p;
}

struct NamedPoints {
  std::string name;
  std::vector<double> points;
};

// GoogleTest prints a parameter with this (instead of dumping its bytes into the test log).
inline void PrintTo(const NamedPoints& set, std::ostream* os) {
  *os << set.name << " (" << set.points.size() / 3 << " points)";
}

// The families every property test runs over (sizes keep each binary within seconds).
inline std::vector<NamedPoints> test_point_sets() {
  std::vector<NamedPoints> sets = {
      {"uniform_2000", uniform_points(2000, 7)},
      {"clustered_2000", clustered_points(2000, 11)},
      {"lattice_30", lattice_points(30)},
      {"sphere_r2_2025", sphere_points(2025)},
      {"slab_2000", slab_points(2000, 1e-9, 13)},
      {"duplicates_500", duplicate_heavy_points(500, 17)},
      {"lattice_3", lattice_points(3)},
  };
  for (int n = 4; n <= 10; ++n)
    sets.push_back({"tiny_" + std::to_string(n), uniform_points(static_cast<std::size_t>(n), 100 + n)});
  return sets;
}

}  // namespace tetmesh::testing
