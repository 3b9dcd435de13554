#include "plc/merge_points.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "tetmesh/error.h"

namespace tetmesh::plc {

MergedPoints merge_points(const std::vector<double>& coordinates, int first_number) {
  const std::size_t n = coordinates.size() / 3;
  for (std::size_t i = 0; i < 3 * n; ++i) {
    // NaN would break the sort's ordering; infinities have no place in a PLC either.
    if (!std::isfinite(coordinates[i]))
      throw Error(ErrorKind::Input,
                  "point " + std::to_string(i / 3 + first_number) + " has a non-finite coordinate");
  }
  auto xyz = [&](int i) { return coordinates.data() + 3 * static_cast<std::size_t>(i); };
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int i, int j) {
    const double *p = xyz(i), *q = xyz(j);
    if (p[0] != q[0]) return p[0] < q[0];
    if (p[1] != q[1]) return p[1] < q[1];
    if (p[2] != q[2]) return p[2] < q[2];
    return i < j;
  });

  // Each run of equal points is represented by its smallest index (the run's first element).
  std::vector<int> representative(n);
  for (std::size_t k = 0; k < n; ++k) {
    bool same = k > 0 && std::equal(xyz(order[k]), xyz(order[k]) + 3, xyz(order[k - 1]));
    representative[order[k]] = same ? representative[order[k - 1]] : order[k];
  }

  MergedPoints merged;
  merged.vertex_of_input.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    int r = representative[i];
    if (r == static_cast<int>(i)) {
      merged.vertex_of_input[i] = static_cast<int>(merged.input_of_vertex.size());
      merged.input_of_vertex.push_back(static_cast<int>(i));
      merged.points.insert(merged.points.end(), xyz(r), xyz(r) + 3);
    } else {
      merged.vertex_of_input[i] = merged.vertex_of_input[r];  // r < i: already numbered
      ++merged.duplicates;
    }
  }
  return merged;
}

}  // namespace tetmesh::plc
