#include "plc/ear_clipping.h"

#include "plc/projection.h"
#include "predicates/predicates.h"

namespace tetmesh::plc {

std::vector<std::array<int, 3>> ear_clip(const std::vector<double>& points,
                                         const std::vector<int>& polygon, int axis) {
  std::vector<Point2> xy;
  for (int v : polygon) xy.push_back(drop_axis(points.data() + 3 * std::size_t(v), axis));
  auto orient = [&](int a, int b, int c) {
    return predicates::orient2d(xy[a].data(), xy[b].data(), xy[c].data());
  };
  // The polygon's orientation is the turn at its lowest-leftmost corner: both neighbours lie
  // beyond it, so the turn is convex, and flat only if the polygon folds back on itself there.
  std::vector<int> ring;
  for (int i = 0; i < static_cast<int>(polygon.size()); ++i) ring.push_back(i);
  int n = static_cast<int>(ring.size());
  int low = 0;
  for (int i = 1; i < n; ++i)
    if (xy[i] < xy[low]) low = i;
  double turn = orient((low + n - 1) % n, low, (low + 1) % n);
  if (turn == 0) return {};
  const int ccw = turn > 0 ? 1 : -1;

  std::vector<std::array<int, 3>> triangles;
  while (n > 3) {
    bool clipped = false;
    for (int k = 0; k < n && !clipped; ++k) {
      int a = ring[(k + n - 1) % n], b = ring[k], c = ring[(k + 1) % n];
      if (orient(a, b, c) * ccw <= 0) continue;
      bool empty = true;
      for (int m = 0; m < n && empty; ++m) {
        int d = ring[m];
        if (d == a || d == b || d == c) continue;
        empty = !(orient(a, b, d) * ccw >= 0 && orient(b, c, d) * ccw >= 0 &&
                  orient(c, a, d) * ccw >= 0);
      }
      if (!empty) continue;
      triangles.push_back({polygon[a], polygon[b], polygon[c]});
      ring.erase(ring.begin() + k);
      --n;
      clipped = true;
    }
    if (!clipped) return {};
  }
  if (orient(ring[0], ring[1], ring[2]) == 0) return {};
  triangles.push_back({polygon[ring[0]], polygon[ring[1]], polygon[ring[2]]});
  return triangles;
}

}  // namespace tetmesh::plc
