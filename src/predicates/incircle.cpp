// incircle: floating-point filter (bound derived in error_bounds.h), the compensated
// stage (compensated.h), then the exact determinant (exact_evaluation.h).
#include <cmath>

#include "predicates/compensated.h"
#include "predicates/error_bounds.h"
#include "predicates/exact_unscaled.h"
#include "predicates/exact_evaluation.h"
#include "predicates/exact_predicates.h"
#include "predicates/predicates.h"

namespace tetmesh::predicates {

double incircle_exact_general(const double* a, const double* b, const double* c, const double* d) {
  const double* points[4] = {a, b, c, d};
  return evaluate_exact<4, 2>(points, 4, [](const auto& p) { return incircle_determinant(p); });
}

double incircle_exact(const double* a, const double* b, const double* c, const double* d) {
  double value;
  if (incircle_exact_unscaled(a, b, c, d, value)) return value;
  return incircle_exact_general(a, b, c, d);
}

double incircle(const double* a, const double* b, const double* c, const double* d) {
  const double adx = a[0] - d[0];
  const double ady = a[1] - d[1];
  const double bdx = b[0] - d[0];
  const double bdy = b[1] - d[1];
  const double cdx = c[0] - d[0];
  const double cdy = c[1] - d[1];
  const double bdxcdy = bdx * cdy;
  const double bdycdx = bdy * cdx;
  const double cdxady = cdx * ady;
  const double adxcdy = adx * cdy;
  const double adxbdy = adx * bdy;
  const double bdxady = bdx * ady;
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  const double det =
      alift * (bdxcdy - bdycdx) + blift * (cdxady - adxcdy) + clift * (adxbdy - bdxady);
  const double permanent = alift * (std::fabs(bdxcdy) + std::fabs(bdycdx)) +
                           blift * (std::fabs(cdxady) + std::fabs(adxcdy)) +
                           clift * (std::fabs(adxbdy) + std::fabs(bdxady));
  const double bound = kIncircleBound * permanent;
  if (std::fabs(det) > bound) {
    constexpr double lowest = kFilterLowestDegree4;
    const double tiny = below_filter_range(adx, lowest) + below_filter_range(ady, lowest) +
                      below_filter_range(bdx, lowest) + below_filter_range(bdy, lowest) +
                      below_filter_range(cdx, lowest) + below_filter_range(cdy, lowest);
    if (tiny == 0) return det;
  }
  double value;
  if (incircle_compensated(a, b, c, d, permanent, value)) return value;
  return incircle_exact(a, b, c, d);
}

}  // namespace tetmesh::predicates
