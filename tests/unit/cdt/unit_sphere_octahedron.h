// The octahedron subdivided `levels` times, every new vertex pushed onto the unit sphere: the
// base of the star-shaped test surfaces (bumpy spheres) of the CDT tests.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace tetmesh::cdt::test {

struct SphereMesh {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 3>> triangles;  // outward, counterclockwise
};

inline SphereMesh unit_sphere_octahedron(int levels) {
  SphereMesh s;
  s.points = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  s.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4},
                 {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto middle = [&](int a, int b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      std::array<double, 3> m;
      double len = 0;
      for (std::size_t k = 0; k < 3; ++k) {
        m[k] = s.points[static_cast<std::size_t>(a)][k] + s.points[static_cast<std::size_t>(b)][k];
        len += m[k] * m[k];
      }
      for (double& x : m) x /= std::sqrt(len);
      s.points.push_back(m);
      return mid[key] = static_cast<int>(s.points.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& t : s.triangles) {
      const int ab = middle(t[0], t[1]), bc = middle(t[1], t[2]), ca = middle(t[2], t[0]);
      next.push_back({t[0], ab, ca});
      next.push_back({ab, t[1], bc});
      next.push_back({ca, bc, t[2]});
      next.push_back({ab, bc, ca});
    }
    s.triangles = next;
  }
  return s;
}

}  // namespace tetmesh::cdt::test
