// Inline fast paths for the two predicates on the Delaunay core's hot path.
//
// Semi-static filters: the same expression trees as predicates/orient.cpp and insphere.cpp
// (so the rounding-error counts K of predicates/error_bounds.h apply: K = 8 for orient3d,
// K = 16 for insphere), but the permanent P (the expression evaluated on absolute values) is
// bounded from quantities the filter has at hand instead of being evaluated:
//   |det_computed - det| <= gamma_K * P,   gamma_K = K u / (1 - K u),  u = 2^-53.
// The differences are rounded, but the exact ones exceed them by at most a factor 1/(1-u),
// which the slack in the constants below covers (together with the rounding of the bound).
//
// orient3d: each of the 6 monomials is a product of 3 differences, so P <= 6 M^3 with M the
// largest |coordinate difference|: |error| <= 5.33e-15 M^3; we use 6e-15.
//
// insphere: P = sum_i lift_i * perm(minor_i), where lift_i = x_i^2 + y_i^2 + z_i^2 of point i
// (relative to e) and the 3x3 minor of the other three points has 6 monomials |x y z| each
// <= L^(3/2), L = max_i lift_i. So P <= 4 * L * 6 L^(3/2) = 24 L^(5/2), |error| <= 4.27e-14
// L^(5/2). Squared, to avoid the root: the filter answers when det^2 > (4.5e-14)^2 L^5
// (5% slack on the bound; the squares' own rounding is a few u). The lifts are needed for
// the determinant anyway, so the bound costs four multiplications.
//
// Range. The (1 + delta) model ignores underflow and overflow, so orient3d answers only when
// 2^-100 <= M <= 2^100, insphere only when 2^-180 <= L <= 2^180 (so L^5 and det^2, at most
// 2^910, stay finite and normal). A difference below that range can still underflow in a
// product, but each such event adds an absolute error below 2^-1074 that later operations
// amplify by at most M^2 <= 2^200 (orient3d) or L^2 <= 2^360 (insphere), astronomically below
// the slack of the bound (>= 1e-15 M^3 >= 2^-350, resp. 2e-15 L^(5/2) >= 2^-500).
// Outside the range, or when |det| is within the bound, the caller runs the exact predicate.
#pragma once

#include <cmath>

namespace tetmesh::delaunay::fast {

constexpr double kRangeLow = 0x1p-100;
constexpr double kRangeHigh = 0x1p100;
constexpr double kOrient3dConstant = 6e-15;
constexpr double kInsphereConstant = 4.5e-14;
constexpr double kInsphereConstantSquared = kInsphereConstant * kInsphereConstant;
constexpr double kLiftLow = 0x1p-180;
constexpr double kLiftHigh = 0x1p180;

inline double max3(double a, double b, double c) {
  const double m = a > b ? a : b;
  return m > c ? m : c;
}

// Sign of predicates::orient3d(a, b, c, d) (+1 / -1), or 0 when the filter cannot decide.
inline int orient3d_sign(const double* a, const double* b, const double* c, const double* d) {
  const double adx = a[0] - d[0], ady = a[1] - d[1], adz = a[2] - d[2];
  const double bdx = b[0] - d[0], bdy = b[1] - d[1], bdz = b[2] - d[2];
  const double cdx = c[0] - d[0], cdy = c[1] - d[1], cdz = c[2] - d[2];
  const double det = adz * (bdx * cdy - bdy * cdx) + bdz * (cdx * ady - cdy * adx) +
                     cdz * (adx * bdy - ady * bdx);
  const double m = max3(max3(std::fabs(adx), std::fabs(ady), std::fabs(adz)),
                        max3(std::fabs(bdx), std::fabs(bdy), std::fabs(bdz)),
                        max3(std::fabs(cdx), std::fabs(cdy), std::fabs(cdz)));
  if (!(m >= kRangeLow && m <= kRangeHigh)) return 0;
  const double bound = kOrient3dConstant * (m * m * m);
  if (det > bound) return 1;
  if (det < -bound) return -1;
  return 0;
}

// Sign of predicates::insphere(a, b, c, d, e) (+1 / -1), or 0 when the filter cannot decide.
inline int insphere_sign(const double* a, const double* b, const double* c, const double* d,
                         const double* e) {
  const double* p[4] = {a, b, c, d};
  double x[4], y[4], z[4], lift[4];
  for (int i = 0; i < 4; ++i) {
    x[i] = p[i][0] - e[0];
    y[i] = p[i][1] - e[1];
    z[i] = p[i][2] - e[2];
    lift[i] = (x[i] * x[i] + y[i] * y[i]) + z[i] * z[i];
  }
  const double l01 = lift[0] > lift[1] ? lift[0] : lift[1];
  const double l23 = lift[2] > lift[3] ? lift[2] : lift[3];
  const double big = l01 > l23 ? l01 : l23;
  if (!(big >= kLiftLow && big <= kLiftHigh)) return 0;
  const double m01 = x[0] * y[1] - x[1] * y[0], m02 = x[0] * y[2] - x[2] * y[0];
  const double m03 = x[0] * y[3] - x[3] * y[0], m12 = x[1] * y[2] - x[2] * y[1];
  const double m13 = x[1] * y[3] - x[3] * y[1], m23 = x[2] * y[3] - x[3] * y[2];
  const double m_bcd = (z[1] * m23 - z[2] * m13) + z[3] * m12;
  const double m_acd = (z[0] * m23 - z[2] * m03) + z[3] * m02;
  const double m_abd = (z[0] * m13 - z[1] * m03) + z[3] * m01;
  const double m_abc = (z[0] * m12 - z[1] * m02) + z[2] * m01;
  const double det = (lift[1] * m_acd - lift[0] * m_bcd) + (lift[3] * m_abc - lift[2] * m_abd);
  const double big2 = big * big;
  // Written so that a NaN anywhere abstains (every comparison with NaN is false).
  if (det * det > kInsphereConstantSquared * (big2 * big2 * big)) return det > 0 ? 1 : -1;
  return 0;
}

}  // namespace tetmesh::delaunay::fast
