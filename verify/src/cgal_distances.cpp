// Distances of rounded Steiner points from planes and lines, compared exactly with a bound:
// an interval filter settles the clear cases (most points are far off or well within), exact
// rationals (CGAL::Gmpq) the rest. Squared quantities avoid square roots and divisions.
#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>

#include <cmath>
#include <type_traits>

#include "exact_geometry.h"

namespace tetverify::exact {
namespace {

using Interval = CGAL::Interval_nt<>;
using Rational = CGAL::Gmpq;

template <class NT>
struct V3 {
  NT x, y, z;
};
template <class NT>
V3<NT> diff(const double* p, const double* q) {
  return {NT(p[0]) - NT(q[0]), NT(p[1]) - NT(q[1]), NT(p[2]) - NT(q[2])};
}
template <class NT>
V3<NT> cross(const V3<NT>& a, const V3<NT>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class NT>
NT dot(const V3<NT>& a, const V3<NT>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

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
  V3<NT> n = cross(diff<NT>(b, a), diff<NT>(c, a));
  NT det = dot(n, diff<NT>(p, a)), limit = NT(bound) * NT(bound) * dot(n, n);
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
  V3<double> n = cross(diff<double>(b, a), diff<double>(c, a));
  *distance = std::fabs(dot(n, diff<double>(p, a))) / std::sqrt(dot(n, n));
  int filtered = -1;
  bool near = plane_test<Interval>(a, b, c, p, bound, &filtered);
  if (filtered >= 0) return near;
  return plane_test<Rational>(a, b, c, p, bound, nullptr);
}

bool segment_step_within(const double* a, const double* b, const double* v, const double* p,
                         double bound, double* distance) {
  V3<double> e = diff<double>(b, a), c = cross(diff<double>(p, a), e);
  *distance = std::sqrt(dot(c, c) / dot(e, e));
  // Order along the segment: both dot products strictly positive.
  V3<Interval> ei = diff<Interval>(b, a);
  Interval ahead = dot(diff<Interval>(p, v), ei), before = dot(diff<Interval>(b, p), ei);
  V3<Interval> ci = cross(diff<Interval>(p, a), ei);
  int close = certainly_at_most(dot(ci, ci), Interval(bound) * Interval(bound) * dot(ei, ei));
  if (ahead.sup() <= 0 || before.sup() <= 0 || close == 0) return false;
  if (ahead.inf() > 0 && before.inf() > 0 && close == 1) return true;
  V3<Rational> er = diff<Rational>(b, a), cr = cross(diff<Rational>(p, a), er);
  return dot(diff<Rational>(p, v), er) > 0 && dot(diff<Rational>(b, p), er) > 0 &&
         dot(cr, cr) <= Rational(bound) * Rational(bound) * dot(er, er);
}

}  // namespace tetverify::exact
