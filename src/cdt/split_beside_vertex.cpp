#include "cdt/split_beside_vertex.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "plc/projection.h"

namespace tetmesh::cdt {
namespace {

double dot(const double* u, const double* w) { return u[0] * w[0] + u[1] * w[1] + u[2] * w[2]; }

// v - a minus its component along a-b: v's offset from the line (doubles; a report of where
// v lies, not a decision).
Point3 offset_from_line(const double* v, const double* a, const double* b) {
  const double e[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double w[3] = {v[0] - a[0], v[1] - a[1], v[2] - a[2]};
  const double t = dot(w, e) / dot(e, e);
  return {w[0] - t * e[0], w[1] - t * e[1], w[2] - t * e[2]};
}

bool same(const double* u, const double* w) { return u[0] == w[0] && u[1] == w[1] && u[2] == w[2]; }

// v exactly inside segment s-t (exact collinearity and betweenness).
bool inside(const double* s, const double* t, const double* v) {
  return !same(s, t) && plc::collinear_3d(s, t, v) && plc::strictly_between(s, t, v);
}

}  // namespace

std::vector<Point3> split_points_beside(const double* v, const double* a, const double* b,
                                        const double* p, const double* q) {
  const Point3 d = offset_from_line(v, a, b);
  const Point3 reflection = {v[0] - 2 * d[0], v[1] - 2 * d[1], v[2] - 2 * d[2]};
  std::vector<std::pair<double, Point3>> neighbours;
  for (int i = 0; i < 27; ++i) {
    if (i == 13) continue;  // v itself
    Point3 c;
    const int step[3] = {i % 3 - 1, i / 3 % 3 - 1, i / 9 - 1};
    for (int k = 0; k < 3; ++k)
      c[k] = step[k] == 0 ? v[k] : std::nextafter(v[k], step[k] * std::numeric_limits<double>::infinity());
    const double g[3] = {c[0] - reflection[0], c[1] - reflection[1], c[2] - reflection[2]};
    neighbours.push_back({dot(g, g), c});
  }
  std::stable_sort(neighbours.begin(), neighbours.end(),
                   [](const auto& x, const auto& y) { return x.first < y.first; });
  std::vector<Point3> candidates = {reflection};
  for (const auto& n : neighbours) candidates.push_back(n.second);

  const double e[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
  std::vector<Point3> out;
  for (const Point3& c : candidates) {
    const double* x = c.data();
    if (same(x, v) || same(x, p) || same(x, q)) continue;
    if (std::find(out.begin(), out.end(), c) != out.end()) continue;
    const double w[3] = {x[0] - p[0], x[1] - p[1], x[2] - p[2]};
    const double t = dot(w, e) / dot(e, e);
    if (!(t > 0 && t < 1)) continue;
    if (inside(p, x, v) || inside(x, q, v)) continue;
    out.push_back(c);
  }
  return out;
}

}  // namespace tetmesh::cdt
