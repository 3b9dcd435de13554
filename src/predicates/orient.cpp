// orient2d and orient3d: floating-point filter (bounds derived in error_bounds.h), then the
// exact determinant (exact_evaluation.h).
#include <cmath>

#include "predicates/error_bounds.h"
#include "predicates/exact_unscaled.h"
#include "predicates/exact_evaluation.h"
#include "predicates/exact_predicates.h"
#include "predicates/predicates.h"

namespace tetmesh::predicates {
namespace {

bool same_point(const double* p, const double* q, int dims) {
  for (int k = 0; k < dims; ++k)
    if (p[k] != q[k]) return false;
  return true;
}

}  // namespace

double orient2d_exact_general(const double* a, const double* b, const double* c) {
  const double* points[3] = {a, b, c};
  return evaluate_exact<3, 2>(points, 2, [](const auto& p) { return orient2d_determinant(p); });
}

double orient2d_exact(const double* a, const double* b, const double* c) {
  // Three points on a line x = const or y = const, or two of them the same point: exactly 0,
  // as the evaluation would say.
  for (int k = 0; k < 2; ++k)
    if (a[k] == c[k] && b[k] == c[k]) return 0.0;
  if (same_point(a, b, 2) || same_point(a, c, 2) || same_point(b, c, 2)) return 0.0;
  double value;
  if (orient2d_exact_unscaled(a, b, c, value)) return value;
  return orient2d_exact_general(a, b, c);
}

double orient2d(const double* a, const double* b, const double* c) {
  const double acx = a[0] - c[0];
  const double acy = a[1] - c[1];
  const double bcx = b[0] - c[0];
  const double bcy = b[1] - c[1];
  const double left = acx * bcy;
  const double right = acy * bcx;
  const double det = left - right;
  const double bound = kOrient2dBound * (std::fabs(left) + std::fabs(right));
  if (std::fabs(det) > bound) {
    constexpr double lowest = kFilterLowestDegree2;
    const double tiny = below_filter_range(acx, lowest) + below_filter_range(acy, lowest) +
                      below_filter_range(bcx, lowest) + below_filter_range(bcy, lowest);
    if (tiny == 0) return det;
  }
  return orient2d_exact(a, b, c);
}

double orient3d_exact_general(const double* a, const double* b, const double* c, const double* d) {
  const double* points[4] = {a, b, c, d};
  return evaluate_exact<4, 3>(points, 3, [](const auto& p) { return orient3d_determinant(p); });
}

double orient3d_exact(const double* a, const double* b, const double* c, const double* d) {
  // Four points in a plane x, y or z = const (flat faces of machined parts): exactly 0, as the
  // evaluation would say, without it.
  for (int k = 0; k < 3; ++k)
    if (a[k] == d[k] && b[k] == d[k] && c[k] == d[k]) return 0.0;
  // Two of them the same point (a facet's plane corners tested against the plane): 0 too.
  if (same_point(d, a, 3) || same_point(d, b, 3) || same_point(d, c, 3) || same_point(a, b, 3) ||
      same_point(a, c, 3) || same_point(b, c, 3))
    return 0.0;
  double value;
  if (orient3d_exact_unscaled(a, b, c, d, value)) return value;
  return orient3d_exact_general(a, b, c, d);
}

double orient3d(const double* a, const double* b, const double* c, const double* d) {
  const double adx = a[0] - d[0];
  const double ady = a[1] - d[1];
  const double adz = a[2] - d[2];
  const double bdx = b[0] - d[0];
  const double bdy = b[1] - d[1];
  const double bdz = b[2] - d[2];
  const double cdx = c[0] - d[0];
  const double cdy = c[1] - d[1];
  const double cdz = c[2] - d[2];
  // Expansion along the z column; the permanent reuses the rounded products' magnitudes.
  const double bdxcdy = bdx * cdy;
  const double bdycdx = bdy * cdx;
  const double cdxady = cdx * ady;
  const double cdyadx = cdy * adx;
  const double adxbdy = adx * bdy;
  const double adybdx = ady * bdx;
  const double det = adz * (bdxcdy - bdycdx) + bdz * (cdxady - cdyadx) + cdz * (adxbdy - adybdx);
  const double permanent = std::fabs(adz) * (std::fabs(bdxcdy) + std::fabs(bdycdx)) +
                           std::fabs(bdz) * (std::fabs(cdxady) + std::fabs(cdyadx)) +
                           std::fabs(cdz) * (std::fabs(adxbdy) + std::fabs(adybdx));
  const double bound = kOrient3dBound * permanent;
  if (std::fabs(det) > bound) {
    constexpr double lowest = kFilterLowestDegree3;
    const double tiny = below_filter_range(adx, lowest) + below_filter_range(ady, lowest) +
                      below_filter_range(adz, lowest) + below_filter_range(bdx, lowest) +
                      below_filter_range(bdy, lowest) + below_filter_range(bdz, lowest) +
                      below_filter_range(cdx, lowest) + below_filter_range(cdy, lowest) +
                      below_filter_range(cdz, lowest);
    if (tiny == 0) return det;
  }
  return orient3d_exact(a, b, c, d);
}

}  // namespace tetmesh::predicates
