#include "cdt/outline_triangulation.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include "plc/projection.h"

namespace tetmesh::cdt {
namespace {

using Tri = OutlineTri;

// True when a, b and c all lie on one PLC segment (its endpoints or its Steiner points): they
// are collinear by construction, though rounding may have moved a Steiner point off the line.
bool on_one_segment(const CdtMesh& mesh, const plc::Plc& plc, VertexId a, VertexId b, VertexId c) {
  int segment = -1;
  for (VertexId v : {a, b, c})
    if (mesh.kind(v) == PointKind::OnSegment) segment = mesh.owner(v);
  if (segment < 0) return false;
  const plc::Segment& s = plc.segments[static_cast<std::size_t>(segment)];
  for (VertexId v : {a, b, c}) {
    const bool on = mesh.kind(v) == PointKind::OnSegment ? mesh.owner(v) == segment
                                                         : (v == s.a || v == s.b);
    if (!on) return false;
  }
  return true;
}

// Orientation in the outline's projection, positive for a turn the outline's own way (its
// turn at the lowest vertex), with the segment rule; ok() is false when that turn is flat.
class OutlineTurn {
 public:
  OutlineTurn(const CdtMesh& mesh, const plc::Plc& plc, const std::vector<VertexId>& ring, int axis)
      : mesh_(mesh), plc_(plc), axis_(axis) {
    const std::size_t n = ring.size();
    std::size_t low = 0;
    for (std::size_t i = 1; i < n; ++i)
      if (plc::drop_axis(mesh.point(ring[i]), axis) < plc::drop_axis(mesh.point(ring[low]), axis)) low = i;
    const double turn = raw(ring[(low + n - 1) % n], ring[low], ring[(low + 1) % n]);
    ccw_ = turn > 0 ? 1 : turn < 0 ? -1 : 0;
  }
  bool ok() const { return ccw_ != 0; }
  double operator()(VertexId a, VertexId b, VertexId c) const { return raw(a, b, c) * ccw_; }

 private:
  double raw(VertexId a, VertexId b, VertexId c) const {
    if (on_one_segment(mesh_, plc_, a, b, c)) return 0.0;
    return plc::orient2d_dropped(mesh_.point(a), mesh_.point(b), mesh_.point(c), axis_);
  }
  const CdtMesh& mesh_;
  const plc::Plc& plc_;
  const int axis_;
  double ccw_ = 0;
};

}  // namespace

std::vector<Tri> best_ear_triangulation(const CdtMesh& mesh, const plc::Plc& plc,
                                        const std::vector<VertexId>& outline, int axis,
                                        const std::set<Tri>& preferred) {
  std::vector<VertexId> ring = outline;
  const OutlineTurn orient(mesh, plc, ring, axis);
  if (!orient.ok()) return {};
  auto triangle_shape = [&](VertexId a, VertexId b, VertexId c) {
    const double* p[3] = {mesh.point(a), mesh.point(b), mesh.point(c)};
    double u[3], v[3], edges = 0;
    for (int k = 0; k < 3; ++k) {
      u[k] = p[1][k] - p[0][k];
      v[k] = p[2][k] - p[0][k];
    }
    const double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                         u[0] * v[1] - u[1] * v[0]};
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) edges += (p[i][k] - p[(i + 1) % 3][k]) * (p[i][k] - p[(i + 1) % 3][k]);
    return std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) / edges;
  };
  std::vector<Tri> triangles;
  while (ring.size() > 3) {
    const std::size_t n = ring.size();
    std::size_t best = n;
    double best_shape = -1;
    for (std::size_t k = 0; k < n; ++k) {
      const VertexId a = ring[(k + n - 1) % n], b = ring[k], c = ring[(k + 1) % n];
      if (orient(a, b, c) <= 0) continue;
      bool empty = true;
      for (std::size_t m = 0; m < n && empty; ++m) {
        const VertexId d = ring[m];
        if (d == a || d == b || d == c) continue;
        empty = !(orient(a, b, d) >= 0 && orient(b, c, d) >= 0 &&
                  orient(c, a, d) >= 0);
      }
      if (!empty) continue;
      // Never leave a flat remainder (its corners all on one line): no ear would end it.
      bool flat_rest = true;
      for (std::size_t m = 0; m + 2 < n && flat_rest; ++m) {
        const std::size_t i0 = (k + 1 + m) % n, i1 = (k + 2 + m) % n, i2 = (k + 3 + m) % n;
        if (i0 == k || i1 == k || i2 == k) continue;
        flat_rest = orient(ring[i0], ring[i1], ring[i2]) == 0;
      }
      if (flat_rest) continue;
      Tri key{a, b, c};
      std::sort(key.begin(), key.end());
      const double s = preferred.count(key) ? 1e300 : triangle_shape(a, b, c);
      if (s > best_shape) {
        best_shape = s;
        best = k;
      }
    }
    if (best == n) return {};
    triangles.push_back({ring[(best + n - 1) % n], ring[best], ring[(best + 1) % n]});
    ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(best));
  }
  if (orient(ring[0], ring[1], ring[2]) <= 0) return {};
  triangles.push_back({ring[0], ring[1], ring[2]});
  return triangles;
}

std::vector<std::vector<Tri>> triangulations(const CdtMesh& mesh, const plc::Plc& plc,
                                             const std::vector<VertexId>& ring, int axis,
                                             std::size_t limit) {
  const std::size_t n = ring.size();
  const OutlineTurn orient(mesh, plc, ring, axis);
  if (!orient.ok()) return {};
  // Segments u-v and a-b cross at a point inside both (exact; shared ends do not count).
  auto cross = [&](VertexId u, VertexId v, VertexId a, VertexId b) {
    if (u == a || u == b || v == a || v == b) return false;
    const double o1 = orient(u, v, a), o2 = orient(u, v, b), o3 = orient(a, b, u), o4 = orient(a, b, v);
    return o1 * o2 < 0 && o3 * o4 < 0;
  };
  auto valid = [&](std::size_t i, std::size_t k, std::size_t j) {
    const VertexId a = ring[i], b = ring[k], c = ring[j];
    if (orient(a, b, c) <= 0) return false;
    for (std::size_t m = 0; m < n; ++m) {
      const VertexId d = ring[m];
      if (d == a || d == b || d == c) continue;
      if (orient(a, b, d) >= 0 && orient(b, c, d) >= 0 && orient(c, a, d) >= 0)
        return false;
      const VertexId e = ring[(m + 1) % n];
      if (cross(d, e, a, b) || cross(d, e, b, c) || cross(d, e, c, a)) return false;
    }
    return true;
  };
  // Triangulations of the sub-polygon ring[i..j], memoized at i * n + j.
  std::vector<std::vector<std::vector<Tri>>> memo(n * n);
  std::vector<char> done(n * n, 0);
  std::function<const std::vector<std::vector<Tri>>&(std::size_t, std::size_t)> solve =
      [&](std::size_t i, std::size_t j) -> const std::vector<std::vector<Tri>>& {
    if (done[i * n + j]) return memo[i * n + j];
    std::vector<std::vector<Tri>> out;
    if (j == i + 1) {
      out.push_back({});
    } else {
      for (std::size_t k = i + 1; k < j && out.size() < limit; ++k) {
        if (!valid(i, k, j)) continue;
        const auto left = solve(i, k);
        const auto right = solve(k, j);
        for (const auto& l : left)
          for (const auto& r : right) {
            if (out.size() >= limit) break;
            std::vector<Tri> t = l;
            t.insert(t.end(), r.begin(), r.end());
            t.push_back({ring[i], ring[k], ring[j]});
            out.push_back(std::move(t));
          }
      }
    }
    done[i * n + j] = 1;
    return memo[i * n + j] = std::move(out);
  };
  return solve(0, n - 1);
}

}  // namespace tetmesh::cdt
