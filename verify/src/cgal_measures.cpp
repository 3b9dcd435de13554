// Exact comparisons of volumes and radius-edge ratios: an interval filter decides the clear
// cases, exact rationals (CGAL::Gmpq) the rest. Doubles are dyadic rationals, so every
// quantity below is a polynomial in the input coordinates and is compared without division.
#include <CGAL/Gmpq.h>
#include <CGAL/Interval_nt.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "exact_geometry.h"
#include "exact_vector.h"

namespace tetverify::exact {
namespace {

using Interval = CGAL::Interval_nt<>;
using Rational = CGAL::Gmpq;

// For tet (a, b, c, d) with u = b-a, v = c-a, w = d-a: the circumcentre is a + n / (2 det)
// with n = |u|^2 (v x w) + |v|^2 (w x u) + |w|^2 (u x v), so R^2 = |n|^2 / (4 det^2).
template <class NT>
struct TetTerms {
  NT det;
  NT n2;              // |n|^2
  NT edge2[6];        // squared edge lengths
};
template <class NT>
TetTerms<NT> tet_terms(const double* a, const double* b, const double* c, const double* d) {
  Vec<NT> u = sub<NT>(b, a), v = sub<NT>(c, a), w = sub<NT>(d, a);
  Vec<NT> vw = cross(v, w), wu = cross(w, u), uv = cross(u, v);
  NT uu = dot(u, u), vv = dot(v, v), ww = dot(w, w);
  Vec<NT> n{uu * vw.x + vv * wu.x + ww * uv.x, uu * vw.y + vv * wu.y + ww * uv.y,
            uu * vw.z + vv * wu.z + ww * uv.z};
  Vec<NT> bc = sub<NT>(c, b), bd = sub<NT>(d, b), cd = sub<NT>(d, c);
  return {dot(u, vw), dot(n, n), {uu, vv, ww, dot(bc, bc), dot(bd, bd), dot(cd, cd)}};
}

// R <= q L_min  <=>  |n|^2 <= 4 det^2 q^2 L_i^2 for every edge i.
// Returns 1 (holds), 0 (fails) or -1 (the interval filter cannot tell).
int radius_edge_filtered(const double* a, const double* b, const double* c, const double* d,
                         double q) {
  TetTerms<Interval> t = tet_terms<Interval>(a, b, c, d);
  Interval scale = Interval(4) * CGAL::square(t.det) * Interval(q) * Interval(q);
  bool all_certain = true;
  for (const Interval& e2 : t.edge2) {
    Interval bound = scale * e2;
    if (t.n2.inf() > bound.sup()) return 0;
    if (!(t.n2.sup() <= bound.inf())) all_certain = false;
  }
  return all_certain ? 1 : -1;
}

bool radius_edge_exact(const double* a, const double* b, const double* c, const double* d,
                       double q) {
  TetTerms<Rational> t = tet_terms<Rational>(a, b, c, d);
  Rational scale = Rational(4) * t.det * t.det * Rational(q) * Rational(q);
  for (const Rational& e2 : t.edge2)
    if (t.n2 > scale * e2) return false;
  return true;
}

template <class NT>
NT det3(const double* p, const double* q, const double* r) {
  return NT(p[0]) * (NT(q[1]) * NT(r[2]) - NT(q[2]) * NT(r[1])) -
         NT(p[1]) * (NT(q[0]) * NT(r[2]) - NT(q[2]) * NT(r[0])) +
         NT(p[2]) * (NT(q[0]) * NT(r[1]) - NT(q[1]) * NT(r[0]));
}

Rational cone_sum(const std::vector<WeightedTriangle>& faces) {
  Rational sum(0);
  for (const WeightedTriangle& f : faces) {
    Rational det = det3<Rational>(&f.xyz[0], &f.xyz[3], &f.xyz[6]);
    sum += Rational(f.weight) * det;
  }
  return sum;  // six times the volume
}

}  // namespace

int compare_cone_volumes(const std::vector<WeightedTriangle>& a,
                         const std::vector<WeightedTriangle>& b, double* volume_a,
                         double* volume_b, double* difference) {
  Rational sa = cone_sum(a), sb = cone_sum(b);
  *volume_a = CGAL::to_double(sa / Rational(6));
  *volume_b = CGAL::to_double(sb / Rational(6));
  if (difference) *difference = CGAL::to_double((sa - sb) / Rational(6));
  return sa < sb ? -1 : (sb < sa ? 1 : 0);
}

bool radius_edge_at_most(const double* a, const double* b, const double* c, const double* d,
                         double q, double* ratio) {
  TetTerms<double> t = tet_terms<double>(a, b, c, d);
  double shortest = t.edge2[0];
  for (double e2 : t.edge2) shortest = std::min(shortest, e2);
  *ratio = std::sqrt(t.n2 / (4 * t.det * t.det * shortest));
  int filtered = radius_edge_filtered(a, b, c, d, q);
  if (filtered >= 0) return filtered == 1;
  return radius_edge_exact(a, b, c, d, q);
}

bool volume_at_most(const double* a, const double* b, const double* c, const double* d,
                    double bound, double* volume) {
  // |det(b-a, c-a, d-a)| <= 6 * bound
  TetTerms<double> t = tet_terms<double>(a, b, c, d);
  *volume = std::fabs(t.det) / 6;
  Vec<Interval> u = sub<Interval>(b, a), v = sub<Interval>(c, a), w = sub<Interval>(d, a);
  Interval det = CGAL::abs(dot(u, cross(v, w)));
  Interval limit = Interval(6) * Interval(bound);
  if (det.sup() <= limit.inf()) return true;
  if (det.inf() > limit.sup()) return false;
  Vec<Rational> ue = sub<Rational>(b, a), ve = sub<Rational>(c, a), we = sub<Rational>(d, a);
  return CGAL::abs(dot(ue, cross(ve, we))) <= Rational(6) * Rational(bound);
}

namespace {

// Orientations of 3 * centroid against the tet's corners scaled by 3 (same signs as the
// unscaled points), in number type NT. Returns false as soon as one is negative.
template <class NT>
struct CentroidTest {
  Vec<NT> g, A, B, C, D;
  CentroidTest(const double* a, const double* b, const double* c, const double* d,
               const double* p, const double* q, const double* r)
      : g{NT(p[0]) + NT(q[0]) + NT(r[0]), NT(p[1]) + NT(q[1]) + NT(r[1]),
          NT(p[2]) + NT(q[2]) + NT(r[2])},
        A(scaled(a)), B(scaled(b)), C(scaled(c)), D(scaled(d)) {}
  static Vec<NT> scaled(const double* x) {
    return {NT(3) * NT(x[0]), NT(3) * NT(x[1]), NT(3) * NT(x[2])};
  }
  static Vec<NT> minus(const Vec<NT>& x, const Vec<NT>& y) {
    return {x.x - y.x, x.y - y.y, x.z - y.z};
  }
  static NT orient(const Vec<NT>& o, const Vec<NT>& u, const Vec<NT>& v, const Vec<NT>& w) {
    return dot(minus(u, o), cross(minus(v, o), minus(w, o)));
  }
  std::array<NT, 4> all() const {
    return {orient(g, B, C, D), orient(A, g, C, D), orient(A, B, g, D), orient(A, B, C, g)};
  }
};

}  // namespace

bool tet_contains_centroid(const double* a, const double* b, const double* c, const double* d,
                           const double* p, const double* q, const double* r) {
  // The centroid lies in the triangle's box: boxes apart means outside.
  for (int i = 0; i < 3; ++i) {
    double tlo = std::min({a[i], b[i], c[i], d[i]}), thi = std::max({a[i], b[i], c[i], d[i]});
    if (std::max({p[i], q[i], r[i]}) < tlo || std::min({p[i], q[i], r[i]}) > thi) return false;
  }
  bool certain = true;
  for (const Interval& o : CentroidTest<Interval>(a, b, c, d, p, q, r).all()) {
    if (o.sup() < 0) return false;
    if (!(o.inf() > 0)) certain = false;
  }
  if (certain) return true;
  for (const Rational& o : CentroidTest<Rational>(a, b, c, d, p, q, r).all())
    if (o < 0) return false;
  return true;
}

bool area_at_most(const double* a, const double* b, const double* c, double bound, double* area) {
  // area = |(b - a) x (c - a)| / 2, so area <= A  <=>  |cross|^2 <= 4 A^2.
  Vec<double> cd = cross(sub<double>(b, a), sub<double>(c, a));
  *area = std::sqrt(dot(cd, cd)) / 2;
  Vec<Rational> ce = cross(sub<Rational>(b, a), sub<Rational>(c, a));
  Rational limit = Rational(bound);
  return dot(ce, ce) <= Rational(4) * limit * limit;
}

bool length_at_most(const double* a, const double* b, double bound, double* length) {
  Vec<double> dd = sub<double>(b, a);
  *length = std::sqrt(dot(dd, dd));
  Vec<Rational> de = sub<Rational>(b, a);
  Rational limit = Rational(bound);
  return dot(de, de) <= limit * limit;
}

}  // namespace tetverify::exact
