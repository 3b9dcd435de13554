#include "predicates/exact_differences.h"

#include "predicates/exact_evaluation.h"
#include "predicates/expansion.h"

namespace tetmesh::predicates {
namespace {

// An expansion of at most N components on the stack (same conventions as Expansion).
template <int N>
struct Fixed {
  double c[N];
  int n = 0;
};

// a - b when it is exact (0 when a == b), as Expansion(a) - Expansion(b) holds it.
bool exact_difference(double a, double b, double& x) {
  double tail;
  two_diff(a, b, x, tail);
  return tail == 0;
}

// Expansion(a) * Expansion(b) for doubles a, b (an empty expansion for 0).
Fixed<2> product(double a, double b) {
  Fixed<2> r;
  if (a == 0 || b == 0) return r;
  double x, y;
  two_product(a, b, x, y);
  if (y != 0) r.c[r.n++] = y;
  if (x != 0) r.c[r.n++] = x;
  return r;
}

// e + sign * f (operator+ / operator-: expansion_sum with the same operand order).
template <int A, int B>
Fixed<A + B> sum(const Fixed<A>& e, const Fixed<B>& f, double sign) {
  Fixed<A + B> r;
  r.n = expansion_sum(e.c, e.n, f.c, f.n, sign, r.c);
  return r;
}

// e * Expansion(b) for a double b. With e of one component, Expansion's operator* may scale
// b by e's component instead: two_product is symmetric, so the result is the same.
template <int A>
Fixed<2 * A> scale(const Fixed<A>& e, double b) {
  Fixed<2 * A> r;
  if (e.n == 0 || b == 0) return r;
  r.n = expansion_scale(e.c, e.n, b, r.c);
  return r;
}

// Expansion's operator*(a, b): the longer factor (a on a tie) scaled by each component of the
// shorter one, summed from the first.
template <int A, int B>
Fixed<2 * A * B> multiply(const Fixed<A>& a, const Fixed<B>& b) {
  constexpr int kMax = 2 * A * B;
  Fixed<kMax> acc;
  const bool a_longer = a.n >= b.n;
  const double* longer = a_longer ? a.c : b.c;
  const int nl = a_longer ? a.n : b.n;
  const double* shorter = a_longer ? b.c : a.c;
  const int ns = a_longer ? b.n : a.n;
  if (ns == 0) return acc;
  constexpr int kLonger = A > B ? A : B;
  acc.n = expansion_scale(longer, nl, shorter[0], acc.c);
  for (int k = 1; k < ns; ++k) {
    double term[2 * kLonger];
    const int nt = expansion_scale(longer, nl, shorter[k], term);
    double next[kMax];
    const int nn = expansion_sum(acc.c, acc.n, term, nt, 1.0, next);
    for (int i = 0; i < nn; ++i) acc.c[i] = next[i];
    acc.n = nn;
  }
  return acc;
}

// Expansion::estimate.
template <int N>
double estimate(const Fixed<N>& e) {
  if (e.n == 0) return 0;
  double s = 0;
  for (int i = 0; i < e.n; ++i) s += e.c[i];
  const double top = e.c[e.n - 1];
  return (s > 0) == (top > 0) && s != 0 ? s : top;
}

// The general evaluation would use expansions on unscaled coordinates.
template <int N>
bool unscaled(const double* const (&points)[N], int dims) {
  const ExactPlan plan = plan_exact(points, N, dims);
  return plan.use_expansions && plan.shift == 0;
}

}  // namespace

bool orient2d_exact_differences(const double* a, const double* b, const double* c, double& value) {
  double acx, acy, bcx, bcy;
  if (!exact_difference(a[0], c[0], acx) || !exact_difference(a[1], c[1], acy) ||
      !exact_difference(b[0], c[0], bcx) || !exact_difference(b[1], c[1], bcy))
    return false;
  const double* points[3] = {a, b, c};
  if (!unscaled(points, 2)) return false;
  value = estimate(sum(product(acx, bcy), product(acy, bcx), -1.0));
  return true;
}

bool orient3d_exact_differences(const double* a, const double* b, const double* c, const double* d,
                                double& value) {
  const double* rows[3] = {a, b, c};
  double v[3][3];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k)
      if (!exact_difference(rows[i][k], d[k], v[i][k])) return false;
  const double* points[4] = {a, b, c, d};
  if (!unscaled(points, 3)) return false;
  // orient3d_determinant: v02 * M1 + v12 * M2 + v22 * M3, left to right.
  const Fixed<4> m1 = sum(product(v[1][0], v[2][1]), product(v[1][1], v[2][0]), -1.0);
  const Fixed<4> m2 = sum(product(v[2][0], v[0][1]), product(v[2][1], v[0][0]), -1.0);
  const Fixed<4> m3 = sum(product(v[0][0], v[1][1]), product(v[0][1], v[1][0]), -1.0);
  value = estimate(sum(sum(scale(m1, v[0][2]), scale(m2, v[1][2]), 1.0), scale(m3, v[2][2]), 1.0));
  return true;
}

bool incircle_exact_differences(const double* a, const double* b, const double* c, const double* d,
                                double& value) {
  const double* rows[3] = {a, b, c};
  double x[3], y[3];
  for (int i = 0; i < 3; ++i)
    if (!exact_difference(rows[i][0], d[0], x[i]) || !exact_difference(rows[i][1], d[1], y[i]))
      return false;
  const double* points[4] = {a, b, c, d};
  if (!unscaled(points, 2)) return false;
  // incircle_determinant: lift0 * m0 + lift1 * m1 + lift2 * m2, left to right.
  Fixed<4> lift[3];
  for (int i = 0; i < 3; ++i) lift[i] = sum(product(x[i], x[i]), product(y[i], y[i]), 1.0);
  const Fixed<4> m0 = sum(product(x[1], y[2]), product(y[1], x[2]), -1.0);
  const Fixed<4> m1 = sum(product(x[2], y[0]), product(x[0], y[2]), -1.0);
  const Fixed<4> m2 = sum(product(x[0], y[1]), product(x[1], y[0]), -1.0);
  value = estimate(
      sum(sum(multiply(lift[0], m0), multiply(lift[1], m1), 1.0), multiply(lift[2], m2), 1.0));
  return true;
}

}  // namespace tetmesh::predicates
