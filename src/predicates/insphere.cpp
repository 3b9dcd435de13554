// insphere: floating-point filter (bound derived in error_bounds.h), the compensated stage
// (compensated.h), then the exact determinant (exact_evaluation.h). All evaluate the formula
// of determinants.h.
#include <cmath>

#include "predicates/compensated.h"
#include "predicates/error_bounds.h"
#include "predicates/exact_unscaled.h"
#include "predicates/exact_evaluation.h"
#include "predicates/exact_predicates.h"
#include "predicates/predicates.h"

namespace tetmesh::predicates {

double insphere_exact_general(const double* a, const double* b, const double* c, const double* d,
                              const double* e) {
  const double* points[5] = {a, b, c, d, e};
  return evaluate_exact<5, 3>(points, 5, [](const auto& p) { return insphere_determinant(p); });
}

double insphere_exact(const double* a, const double* b, const double* c, const double* d,
                      const double* e) {
  double value;
  if (insphere_exact_unscaled(a, b, c, d, e, value)) return value;
  return insphere_exact_general(a, b, c, d, e);
}

double insphere(const double* a, const double* b, const double* c, const double* d,
                const double* e) {
  const double* p[4] = {a, b, c, d};
  double x[4], y[4], z[4], lift[4], az[4];
  double tiny = 0;
  for (int i = 0; i < 4; ++i) {
    x[i] = p[i][0] - e[0];
    y[i] = p[i][1] - e[1];
    z[i] = p[i][2] - e[2];
    lift[i] = (x[i] * x[i] + y[i] * y[i]) + z[i] * z[i];
    az[i] = std::fabs(z[i]);
    tiny += below_filter_range(x[i], kFilterLowestDegree5) +
            below_filter_range(y[i], kFilterLowestDegree5) +
            below_filter_range(z[i], kFilterLowestDegree5);
  }
  // 2x2 minors and their permanents (sums of the rounded products' magnitudes).
  double m[4][4], pm[4][4];
  for (int i = 0; i < 4; ++i) {
    for (int j = i + 1; j < 4; ++j) {
      const double l = x[i] * y[j];
      const double r = x[j] * y[i];
      m[i][j] = l - r;
      pm[i][j] = std::fabs(l) + std::fabs(r);
    }
  }
  const double m_bcd = minor3(z[1], z[2], z[3], m[2][3], m[1][3], m[1][2]);
  const double m_acd = minor3(z[0], z[2], z[3], m[2][3], m[0][3], m[0][2]);
  const double m_abd = minor3(z[0], z[1], z[3], m[1][3], m[0][3], m[0][1]);
  const double m_abc = minor3(z[0], z[1], z[2], m[1][2], m[0][2], m[0][1]);
  const double det = (lift[1] * m_acd - lift[0] * m_bcd) + (lift[3] * m_abc - lift[2] * m_abd);
  // The permanent: the same tree over magnitudes.
  auto pminor3 = [](double zp, double zq, double zr, double m_qr, double m_pr, double m_pq) {
    return (zp * m_qr + zq * m_pr) + zr * m_pq;
  };
  const double p_bcd = pminor3(az[1], az[2], az[3], pm[2][3], pm[1][3], pm[1][2]);
  const double p_acd = pminor3(az[0], az[2], az[3], pm[2][3], pm[0][3], pm[0][2]);
  const double p_abd = pminor3(az[0], az[1], az[3], pm[1][3], pm[0][3], pm[0][1]);
  const double p_abc = pminor3(az[0], az[1], az[2], pm[1][2], pm[0][2], pm[0][1]);
  const double permanent =
      (lift[1] * p_acd + lift[0] * p_bcd) + (lift[3] * p_abc + lift[2] * p_abd);
  const double bound = kInsphereBound * permanent;
  if (std::fabs(det) > bound && tiny == 0) return det;
  double value;
  if (insphere_compensated(a, b, c, d, e, permanent, value)) return value;
  return insphere_exact(a, b, c, d, e);
}

}  // namespace tetmesh::predicates
