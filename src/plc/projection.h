// Exact 2D views of coplanar 3D points: dropping one coordinate changes no number, so orient2d
// on the kept pair is the exact sign of the 3D orientation within the plane (up to the sign of
// the plane normal's component on the dropped axis, the same for every triple of the plane).
#pragma once

#include <array>
#include <cmath>

#include "predicates/predicates.h"

namespace tetmesh::plc {

using Point2 = std::array<double, 2>;

// The kept coordinates in cyclic order (axis+1, axis+2), so that orient2d of a projected
// triple has the sign of the normal's component on axis.
inline Point2 drop_axis(const double* p, int axis) {
  return {p[(axis + 1) % 3], p[(axis + 2) % 3]};
}

inline double orient2d_dropped(const double* a, const double* b, const double* c, int axis) {
  Point2 pa = drop_axis(a, axis), pb = drop_axis(b, axis), pc = drop_axis(c, axis);
  return predicates::orient2d(pa.data(), pb.data(), pc.data());
}

// An axis whose projection keeps triangle abc non-degenerate, preferring the largest
// component of its floating-point normal (best conditioned); -1 when a, b, c are collinear.
inline int projection_axis(const double* a, const double* b, const double* c) {
  double u[3], v[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = b[k] - a[k];
    v[k] = c[k] - a[k];
  }
  double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(n[k]) > std::fabs(n[best])) best = k;
  if (orient2d_dropped(a, b, c, best) != 0) return best;
  for (int k = 0; k < 3; ++k)
    if (k != best && orient2d_dropped(a, b, c, k) != 0) return k;
  return -1;
}

// Exact: c lies on the line through a and b (a != b) iff every coordinate projection is
// degenerate.
inline bool collinear_3d(const double* a, const double* b, const double* c) {
  for (int k = 0; k < 3; ++k)
    if (orient2d_dropped(a, b, c, k) != 0) return false;
  return true;
}

// For c collinear with distinct a and b: c lies strictly between them. Comparing along any
// axis on which a and b differ is exact.
inline bool strictly_between(const double* a, const double* b, const double* c) {
  int k = 0;
  while (k < 2 && a[k] == b[k]) ++k;
  return (a[k] < c[k] && c[k] < b[k]) || (b[k] < c[k] && c[k] < a[k]);
}

}  // namespace tetmesh::plc
