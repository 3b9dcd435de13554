#include "tet_measures.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace tetreport {
namespace {

using Vec = std::array<double, 3>;
Vec sub(const double* a, const double* b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kDegrees = 180.0 / 3.14159265358979323846;

}  // namespace

bool tet_is_usable(const tetmesh::MeshData& mesh, std::size_t t) {
  if (mesh.corners_per_tet < 4) return false;
  const std::size_t first = t * static_cast<std::size_t>(mesh.corners_per_tet);
  if (first + 4 > mesh.tets.size()) return false;
  for (int k = 0; k < 4; ++k) {
    const int v = mesh.tets[first + k];
    if (v < 0 || static_cast<std::size_t>(v) >= mesh.num_points()) return false;
  }
  return true;
}

TetMeasures measure_tets(const tetmesh::MeshData& mesh) {
  const std::size_t n = mesh.num_tets();
  TetMeasures m;
  m.usable.assign(n, 0);
  m.volume.assign(n, kNaN);
  m.radius_edge.assign(n, kNaN);
  m.min_dihedral.assign(n, kNaN);
  m.max_dihedral.assign(n, kNaN);
  for (std::size_t t = 0; t < n; ++t) {
    if (!tet_is_usable(mesh, t)) continue;
    m.usable[t] = 1;
    const int* c = &mesh.tets[t * mesh.corners_per_tet];
    const double* p[4];
    for (int k = 0; k < 4; ++k) p[k] = &mesh.points[3 * static_cast<std::size_t>(c[k])];
    const Vec a = sub(p[1], p[0]), b = sub(p[2], p[0]), d = sub(p[3], p[0]);
    const double six_v = dot(a, cross(b, d));
    m.volume[t] = six_v / 6.0;

    // Circumcentre offset from p[0]: (|a|^2 (b x d) + |b|^2 (d x a) + |d|^2 (a x b)) / (2 * 6V).
    const Vec bd = cross(b, d), da = cross(d, a), ab = cross(a, b);
    const double la = dot(a, a), lb = dot(b, b), ld = dot(d, d);
    Vec num;
    for (int k = 0; k < 3; ++k) num[k] = la * bd[k] + lb * da[k] + ld * ab[k];
    const double radius = std::sqrt(dot(num, num)) / (2.0 * std::fabs(six_v));
    double shortest = kInf;
    constexpr int kEdges[6][2] = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
    for (const auto& e : kEdges) {
      const Vec v = sub(p[e[1]], p[e[0]]);
      shortest = std::min(shortest, std::sqrt(dot(v, v)));
    }
    m.radius_edge[t] = six_v == 0 || shortest == 0 ? kInf : radius / shortest;

    // Outward face normals (face k opposite corner k); the dihedral angle at the edge shared
    // by faces k and l is pi minus the angle between their outward normals.
    Vec normal[4];
    for (int k = 0; k < 4; ++k) {
      const double* q0 = p[(k + 1) % 4];
      Vec nk = cross(sub(p[(k + 2) % 4], q0), sub(p[(k + 3) % 4], q0));
      if (dot(nk, sub(p[k], q0)) > 0) nk = {-nk[0], -nk[1], -nk[2]};
      normal[k] = nk;
    }
    double lo = kInf, hi = -kInf;
    for (int k = 0; k < 4; ++k)
      for (int l = k + 1; l < 4; ++l) {
        const double len = std::sqrt(dot(normal[k], normal[k]) * dot(normal[l], normal[l]));
        if (!(len > 0)) continue;
        const double cosine = std::clamp(dot(normal[k], normal[l]) / len, -1.0, 1.0);
        const double angle = 180.0 - std::acos(cosine) * kDegrees;
        lo = std::min(lo, angle);
        hi = std::max(hi, angle);
      }
    if (lo <= hi) {
      m.min_dihedral[t] = lo;
      m.max_dihedral[t] = hi;
    }
  }
  return m;
}

}  // namespace tetreport
