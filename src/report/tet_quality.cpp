#include "report/tet_quality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace tetmesh::report {

namespace {

using Vec = std::array<double, 3>;

Vec sub(const double* a, const double* b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec& a) { return std::sqrt(dot(a, a)); }

// Edges as corner pairs (i, j) followed by the two other corners (k, l): the dihedral angle at
// edge (i, j) is between the faces opposite k and opposite l.
constexpr int kEdges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                              {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};

// Face normals pointing away from the opposite corner (only angles between them matter) and
// the total face area.
double face_normals(const double* const p[4], Vec normal[4]) {
  double area_sum = 0;
  for (int k = 0; k < 4; ++k) {
    const double* q0 = p[(k + 1) % 4];
    const double* q1 = p[(k + 2) % 4];
    const double* q2 = p[(k + 3) % 4];
    Vec nk = cross(sub(q1, q0), sub(q2, q0));
    if (dot(nk, sub(p[k], q0)) > 0) nk = {-nk[0], -nk[1], -nk[2]};
    normal[k] = nk;
    area_sum += norm(nk) / 2.0;
  }
  return area_sum;
}

void angles_from_normals(const Vec normal[4], std::array<double, 6>& angles) {
  for (int e = 0; e < 6; ++e) {
    const Vec& n1 = normal[kEdges[e][2]];
    const Vec& n2 = normal[kEdges[e][3]];
    // Interior angle = pi - angle between the outward normals. acos(cosine) loses digits near
    // 0 and 180 degrees (a 0.001-degree sliver angle came out 4e-7 off relatively, and any
    // angle below about 1e-6 degrees came out 0), so there the angle is atan2 of sine and
    // cosine. In between acos is as accurate and puts exact lattice angles (60, 90, 120) in
    // the same -V histogram bins as before. A zero-area face gives atan2(0, 0) = 0.
    const double cosine = -dot(n1, n2) / (norm(n1) * norm(n2));
    const double radians = std::fabs(cosine) <= 0.9 ? std::acos(cosine)
                                                    : std::atan2(norm(cross(n1, n2)), -dot(n1, n2));
    const double angle = radians * 180.0 / M_PI;
    angles[e] = std::isfinite(angle) ? angle : 0;
  }
}

}  // namespace

TetQuality tet_quality(const double* const p[4]) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  TetQuality q;
  const Vec a = sub(p[1], p[0]), b = sub(p[2], p[0]), d = sub(p[3], p[0]);
  const double six_v = dot(a, cross(b, d));
  q.volume = std::fabs(six_v) / 6.0;

  q.shortest_edge = kInf;
  for (const auto& e : kEdges) {
    const double len = norm(sub(p[e[1]], p[e[0]]));
    q.shortest_edge = std::min(q.shortest_edge, len);
    q.longest_edge = std::max(q.longest_edge, len);
  }

  Vec normal[4];
  const double area_sum = face_normals(p, normal);
  angles_from_normals(normal, q.dihedrals);
  q.min_dihedral = *std::min_element(q.dihedrals.begin(), q.dihedrals.end());
  q.max_dihedral = *std::max_element(q.dihedrals.begin(), q.dihedrals.end());

  // Circumradius: |a|^2 (b x d) + |b|^2 (d x a) + |d|^2 (a x b) over 2 * (6V).
  const Vec bd = cross(b, d), da = cross(d, a), ab = cross(a, b);
  Vec num;
  for (int k = 0; k < 3; ++k) num[k] = dot(a, a) * bd[k] + dot(b, b) * da[k] + dot(d, d) * ab[k];
  const double radius = six_v != 0 ? norm(num) / (2.0 * std::fabs(six_v)) : kInf;
  q.radius_edge_ratio = q.shortest_edge > 0 ? radius / q.shortest_edge : kInf;
  // Inscribed sphere radius r = 3V / (total face area); aspect = longest edge / (2r).
  const double inradius = area_sum > 0 ? 3.0 * q.volume / area_sum : 0;
  q.aspect_ratio = inradius > 0 ? q.longest_edge / (2.0 * inradius) : kInf;
  return q;
}

TetQuality tet_quality(const MeshData& mesh, std::size_t t) {
  const int* c = &mesh.tets[t * static_cast<std::size_t>(mesh.corners_per_tet)];
  const double* p[4];
  for (int k = 0; k < 4; ++k) p[k] = &mesh.points[3 * static_cast<std::size_t>(c[k])];
  return tet_quality(p);
}

}  // namespace tetmesh::report
