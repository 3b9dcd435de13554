// Distances of rounded Steiner points from planes and lines, compared exactly with a bound:
// an interval filter settles the clear cases (most points are far off or well within), exact
// rationals (CGAL::Gmpq) the rest. Squared quantities avoid square roots and divisions.
#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>

#include <cmath>
#include <type_traits>

#include "exact_geometry.h"
#include "exact_vector.h"

namespace tetverify::exact {
namespace {

using Interval = CGAL::Interval_nt<>;
using Rational = CGAL::Gmpq;

// lhs <= rhs: 1 certainly, 0 certainly not, -1 the intervals overlap.
int certainly_at_most(const Interval& lhs, const Interval& rhs) {
  if (lhs.sup() <= rhs.inf()) return 1;
  if (lhs.inf() > rhs.sup()) return 0;
  return -1;
}

// Distance from the plane: det^2 <= bound^2 |n|^2 with n = (b-a) x (c-a), det = n.(p-a).
template <class NT>
bool plane_test(const double* a, const double* b, const double* c, const double* p, double bound,
                int* filtered) {
  Vec<NT> n = cross(sub<NT>(b, a), sub<NT>(c, a));
  NT det = dot(n, sub<NT>(p, a)), limit = NT(bound) * NT(bound) * dot(n, n);
  if constexpr (std::is_same_v<NT, Interval>) {
    *filtered = certainly_at_most(det * det, limit);
    return *filtered == 1;
  } else {
    (void)filtered;
    return det * det <= limit;
  }
}

}  // namespace

bool plane_distance_at_most(const double* a, const double* b, const double* c, const double* p,
                            double bound, double* distance) {
  Vec<double> n = cross(sub<double>(b, a), sub<double>(c, a));
  *distance = std::fabs(dot(n, sub<double>(p, a))) / std::sqrt(dot(n, n));
  int filtered = -1;
  bool near = plane_test<Interval>(a, b, c, p, bound, &filtered);
  if (filtered >= 0) return near;
  return plane_test<Rational>(a, b, c, p, bound, nullptr);
}

bool segment_step_within(const double* a, const double* b, const double* v, const double* p,
                         double bound, double* distance) {
  Vec<double> e = sub<double>(b, a), c = cross(sub<double>(p, a), e);
  *distance = std::sqrt(dot(c, c) / dot(e, e));
  // Order along the segment: both dot products strictly positive.
  Vec<Interval> ei = sub<Interval>(b, a);
  Interval ahead = dot(sub<Interval>(p, v), ei), before = dot(sub<Interval>(b, p), ei);
  Vec<Interval> ci = cross(sub<Interval>(p, a), ei);
  int close = certainly_at_most(dot(ci, ci), Interval(bound) * Interval(bound) * dot(ei, ei));
  if (ahead.sup() <= 0 || before.sup() <= 0 || close == 0) return false;
  if (ahead.inf() > 0 && before.inf() > 0 && close == 1) return true;
  Vec<Rational> er = sub<Rational>(b, a), cr = cross(sub<Rational>(p, a), er);
  return dot(sub<Rational>(p, v), er) > 0 && dot(sub<Rational>(b, p), er) > 0 &&
         dot(cr, cr) <= Rational(bound) * Rational(bound) * dot(er, er);
}

}  // namespace tetverify::exact
