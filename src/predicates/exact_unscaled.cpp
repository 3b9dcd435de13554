#include "predicates/exact_unscaled.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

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

// Expansion(a) - Expansion(b): the exact difference, head and tail (zeros dropped).
Fixed<2> difference(double a, double b) {
  Fixed<2> r;
  double x, y;
  two_diff(a, b, x, y);
  if (y != 0) r.c[r.n++] = y;
  if (x != 0) r.c[r.n++] = x;
  return r;
}

// e + sign * f (Expansion's operator+ / operator-: the same operand order).
template <int A, int B>
Fixed<A + B> sum(const Fixed<A>& e, const Fixed<B>& f, double sign) {
  Fixed<A + B> r;
  r.n = expansion_sum(e.c, e.n, f.c, f.n, sign, r.c);
  return r;
}

// Expansion's operator*(a, b): the longer factor (a on a tie) scaled by each component of the
// shorter one, the scaled copies summed from the first.
template <int A, int B>
Fixed<2 * A * B> multiply(const Fixed<A>& a, const Fixed<B>& b) {
  constexpr int kMax = 2 * A * B;
  constexpr int kLonger = A > B ? A : B;
  Fixed<kMax> acc;
  const bool a_longer = a.n >= b.n;
  const double* longer = a_longer ? a.c : b.c;
  const int nl = a_longer ? a.n : b.n;
  const double* shorter = a_longer ? b.c : a.c;
  const int ns = a_longer ? b.n : a.n;
  if (ns == 0) return acc;
  if (nl == 1) {  // expansion_scale of one component by one, inline (the common case)
    double x, y;
    two_product(longer[0], shorter[0], x, y);
    if (y != 0) acc.c[acc.n++] = y;
    if (x != 0) acc.c[acc.n++] = x;
    return acc;
  }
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

// Expansion(a) * Expansion(b) for doubles a, b: multiply() of two single components, inline.
Fixed<2> product(double a, double b) {
  Fixed<2> r;
  if (a == 0 || b == 0) return r;
  double x, y;
  two_product(a, b, x, y);
  if (y != 0) r.c[r.n++] = y;
  if (x != 0) r.c[r.n++] = x;
  return r;
}

// multiply(Expansion(b), e) for a double b: when e has one component, multiply() scales b by it
// instead, and two_product is symmetric, so the result is the same.
template <int A>
Fixed<2 * A> scale(const Fixed<A>& e, double b) {
  Fixed<2 * A> r;
  if (e.n == 0 || b == 0) return r;
  r.n = expansion_scale(e.c, e.n, b, r.c);
  return r;
}

// True when each difference has at most one component (is exact in doubles).
template <int N>
bool all_single(const Fixed<2> (&d)[N]) {
  for (const Fixed<2>& x : d)
    if (x.n > 1) return false;
  return true;
}

double head(const Fixed<2>& d) { return d.n == 0 ? 0.0 : d.c[0]; }

// A one-component view of an exact difference (insphere's case).
Fixed<1> single(const Fixed<2>& d) {
  Fixed<1> r;
  if (d.n == 1) r.c[r.n++] = d.c[0];
  return r;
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

// The general evaluation would run on expansions of the unscaled coordinates.
template <int N>
bool unscaled(const double* const (&points)[N], int dims) {
  // Quick accept: nonzero magnitudes in [2^-100, 2^190) have their highest bit at most
  // kExactHighestBinade and their lowest at least 2^-152 >= 2^kExactLowestBit, which is exactly
  // when plan_exact chooses unscaled expansions.
  bool inside = true;
  for (int i = 0; i < N; ++i) {
    for (int k = 0; k < dims; ++k) {
      const double m = std::fabs(points[i][k]);
      inside = inside && (m == 0 || (m >= 0x1p-100 && m < 0x1p190));
    }
  }
  if (inside) return true;
  const ExactPlan plan = plan_exact(points, N, dims);
  return plan.use_expansions && plan.shift == 0;
}

// Expansions of run-time length, for insphere with two-part differences: fixed worst-case
// buffers would take hundreds of kilobytes, the actual expansions are a few dozen components.
// They live in a per-thread bump arena of chunks (a chunk never moves, so earlier results stay
// valid), emptied after each evaluation. The operations are Fixed's: the same kernels on the
// same operands in the same order as Expansion's operators, so the same double. (Compressing
// the expansions, Shewchuk 1997 sec. 2.8, was tried: on sphere.smesh's nearly cospherical
// points it saved nothing, the expansions stay short.)
class Arena {
 public:
  double* take(int n) {
    const std::size_t need = static_cast<std::size_t>(n > 0 ? n : 1);
    if (chunk_ == chunks_.size() || used_ + need > chunks_[chunk_].size()) {
      if (chunk_ < chunks_.size()) ++chunk_;
      while (chunk_ < chunks_.size() && chunks_[chunk_].size() < need) ++chunk_;
      if (chunk_ == chunks_.size()) chunks_.emplace_back(std::max<std::size_t>(need, 8192));
      used_ = 0;
    }
    double* at = chunks_[chunk_].data() + used_;
    used_ += need;
    return at;
  }
  void clear() {
    chunk_ = 0;
    used_ = 0;
  }

 private:
  std::vector<std::vector<double>> chunks_;
  std::size_t chunk_ = 0, used_ = 0;
};

struct Dynamic {
  const double* c = nullptr;
  int n = 0;
};

Dynamic dynamic_difference(Arena& arena, double a, double b) {
  const Fixed<2> d = difference(a, b);
  double* h = arena.take(2);
  for (int i = 0; i < d.n; ++i) h[i] = d.c[i];
  return {h, d.n};
}

Dynamic dynamic_sum(Arena& arena, const Dynamic& e, const Dynamic& f, double sign) {
  double* h = arena.take(e.n + f.n);
  return {h, expansion_sum(e.c, e.n, f.c, f.n, sign, h)};
}

// Expansion's operator*: the longer factor (a on a tie) scaled by each component of the
// shorter, the scaled copies summed from the first.
Dynamic dynamic_product(Arena& arena, const Dynamic& a, const Dynamic& b) {
  const Dynamic& longer = a.n >= b.n ? a : b;
  const Dynamic& shorter = a.n >= b.n ? b : a;
  if (shorter.n == 0) return {};
  double* h = arena.take(2 * longer.n);
  Dynamic acc{h, expansion_scale(longer.c, longer.n, shorter.c[0], h)};
  for (int k = 1; k < shorter.n; ++k) {
    double* t = arena.take(2 * longer.n);
    const Dynamic term{t, expansion_scale(longer.c, longer.n, shorter.c[k], t)};
    acc = dynamic_sum(arena, acc, term, 1.0);
  }
  return acc;
}

double dynamic_estimate(const Dynamic& e) {
  if (e.n == 0) return 0;
  double s = 0;
  for (int i = 0; i < e.n; ++i) s += e.c[i];
  const double top = e.c[e.n - 1];
  return (s > 0) == (top > 0) && s != 0 ? s : top;
}

// insphere_determinant on two-part differences (points already known to need no scaling).
double insphere_two_part(const double* const (&points)[5]) {
  thread_local Arena arena;
  arena.clear();
  const double* e = points[4];
  Dynamic x[4], y[4], z[4], lift[4];
  for (int i = 0; i < 4; ++i) {
    x[i] = dynamic_difference(arena, points[i][0], e[0]);
    y[i] = dynamic_difference(arena, points[i][1], e[1]);
    z[i] = dynamic_difference(arena, points[i][2], e[2]);
    lift[i] = dynamic_sum(arena,
                          dynamic_sum(arena, dynamic_product(arena, x[i], x[i]),
                                      dynamic_product(arena, y[i], y[i]), 1.0),
                          dynamic_product(arena, z[i], z[i]), 1.0);
  }
  auto m2 = [&](int i, int j) {
    return dynamic_sum(arena, dynamic_product(arena, x[i], y[j]), dynamic_product(arena, x[j], y[i]),
                       -1.0);
  };
  const Dynamic m01 = m2(0, 1), m02 = m2(0, 2), m03 = m2(0, 3);
  const Dynamic m12 = m2(1, 2), m13 = m2(1, 3), m23 = m2(2, 3);
  auto minor3 = [&](const Dynamic& zp, const Dynamic& zq, const Dynamic& zr, const Dynamic& m_qr,
                    const Dynamic& m_pr, const Dynamic& m_pq) {
    return dynamic_sum(arena,
                       dynamic_sum(arena, dynamic_product(arena, zp, m_qr),
                                   dynamic_product(arena, zq, m_pr), -1.0),
                       dynamic_product(arena, zr, m_pq), 1.0);
  };
  const Dynamic m_bcd = minor3(z[1], z[2], z[3], m23, m13, m12);
  const Dynamic m_acd = minor3(z[0], z[2], z[3], m23, m03, m02);
  const Dynamic m_abd = minor3(z[0], z[1], z[3], m13, m03, m01);
  const Dynamic m_abc = minor3(z[0], z[1], z[2], m12, m02, m01);
  const Dynamic left = dynamic_sum(arena, dynamic_product(arena, lift[1], m_acd),
                                   dynamic_product(arena, lift[0], m_bcd), -1.0);
  const Dynamic right = dynamic_sum(arena, dynamic_product(arena, lift[3], m_abc),
                                    dynamic_product(arena, lift[2], m_abd), -1.0);
  return dynamic_estimate(dynamic_sum(arena, left, right, 1.0));
}

}  // namespace

bool orient2d_exact_unscaled(const double* a, const double* b, const double* c, double& value) {
  const double* points[3] = {a, b, c};
  if (!unscaled(points, 2)) return false;
  // orient2d_determinant
  const Fixed<2> d[4] = {difference(a[0], c[0]), difference(a[1], c[1]),
                         difference(b[0], c[0]), difference(b[1], c[1])};
  const Fixed<2> &acx = d[0], &acy = d[1], &bcx = d[2], &bcy = d[3];
  if (all_single(d))
    value = estimate(sum(product(head(acx), head(bcy)), product(head(acy), head(bcx)), -1.0));
  else
    value = estimate(sum(multiply(acx, bcy), multiply(acy, bcx), -1.0));
  return true;
}

bool orient3d_exact_unscaled(const double* a, const double* b, const double* c, const double* d,
                             double& value) {
  const double* points[4] = {a, b, c, d};
  if (!unscaled(points, 3)) return false;
  // orient3d_determinant: v02 * M1 + v12 * M2 + v22 * M3, left to right.
  Fixed<2> v[3][3];
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) v[i][k] = difference(points[i][k], d[k]);
  bool single_differences = true;
  for (const auto& row : v) single_differences = single_differences && all_single(row);
  if (single_differences) {
    double w[3][3];
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) w[i][k] = head(v[i][k]);
    const Fixed<4> m1 = sum(product(w[1][0], w[2][1]), product(w[1][1], w[2][0]), -1.0);
    const Fixed<4> m2 = sum(product(w[2][0], w[0][1]), product(w[2][1], w[0][0]), -1.0);
    const Fixed<4> m3 = sum(product(w[0][0], w[1][1]), product(w[0][1], w[1][0]), -1.0);
    value = estimate(
        sum(sum(scale(m1, w[0][2]), scale(m2, w[1][2]), 1.0), scale(m3, w[2][2]), 1.0));
    return true;
  }
  const Fixed<16> m1 = sum(multiply(v[1][0], v[2][1]), multiply(v[1][1], v[2][0]), -1.0);
  const Fixed<16> m2 = sum(multiply(v[2][0], v[0][1]), multiply(v[2][1], v[0][0]), -1.0);
  const Fixed<16> m3 = sum(multiply(v[0][0], v[1][1]), multiply(v[0][1], v[1][0]), -1.0);
  value = estimate(sum(sum(multiply(v[0][2], m1), multiply(v[1][2], m2), 1.0),
                       multiply(v[2][2], m3), 1.0));
  return true;
}

bool incircle_exact_unscaled(const double* a, const double* b, const double* c, const double* d,
                             double& value) {
  const double* points[4] = {a, b, c, d};
  if (!unscaled(points, 2)) return false;
  // incircle_determinant: lift0 * m0 + lift1 * m1 + lift2 * m2, left to right.
  Fixed<2> x[3], y[3];
  Fixed<16> lift[3];
  for (int i = 0; i < 3; ++i) {
    x[i] = difference(points[i][0], d[0]);
    y[i] = difference(points[i][1], d[1]);
    lift[i] = sum(multiply(x[i], x[i]), multiply(y[i], y[i]), 1.0);
  }
  const Fixed<16> m0 = sum(multiply(x[1], y[2]), multiply(y[1], x[2]), -1.0);
  const Fixed<16> m1 = sum(multiply(x[2], y[0]), multiply(x[0], y[2]), -1.0);
  const Fixed<16> m2 = sum(multiply(x[0], y[1]), multiply(x[1], y[0]), -1.0);
  value = estimate(
      sum(sum(multiply(lift[0], m0), multiply(lift[1], m1), 1.0), multiply(lift[2], m2), 1.0));
  return true;
}

bool insphere_exact_unscaled(const double* a, const double* b, const double* c, const double* d,
                             const double* e, double& value) {
  const double* points[5] = {a, b, c, d, e};
  Fixed<1> x[4], y[4], z[4];
  bool exact_differences = true;
  for (int i = 0; i < 4 && exact_differences; ++i) {
    const Fixed<2> dx = difference(points[i][0], e[0]);
    const Fixed<2> dy = difference(points[i][1], e[1]);
    const Fixed<2> dz = difference(points[i][2], e[2]);
    exact_differences = dx.n <= 1 && dy.n <= 1 && dz.n <= 1;
    x[i] = single(dx);
    y[i] = single(dy);
    z[i] = single(dz);
  }
  if (!unscaled(points, 3)) return false;
  if (!exact_differences) {
    value = insphere_two_part(points);
    return true;
  }
  // insphere_determinant: (lift1 * M_acd - lift0 * M_bcd) + (lift3 * M_abc - lift2 * M_abd).
  Fixed<6> lift[4];
  for (int i = 0; i < 4; ++i)
    lift[i] = sum(sum(multiply(x[i], x[i]), multiply(y[i], y[i]), 1.0), multiply(z[i], z[i]), 1.0);
  auto m2 = [&](int i, int j) { return sum(multiply(x[i], y[j]), multiply(x[j], y[i]), -1.0); };
  const Fixed<4> m01 = m2(0, 1), m02 = m2(0, 2), m03 = m2(0, 3);
  const Fixed<4> m12 = m2(1, 2), m13 = m2(1, 3), m23 = m2(2, 3);
  auto minor3 = [](const Fixed<1>& zp, const Fixed<1>& zq, const Fixed<1>& zr,
                   const Fixed<4>& m_qr, const Fixed<4>& m_pr, const Fixed<4>& m_pq) {
    return sum(sum(multiply(zp, m_qr), multiply(zq, m_pr), -1.0), multiply(zr, m_pq), 1.0);
  };
  const Fixed<24> m_bcd = minor3(z[1], z[2], z[3], m23, m13, m12);
  const Fixed<24> m_acd = minor3(z[0], z[2], z[3], m23, m03, m02);
  const Fixed<24> m_abd = minor3(z[0], z[1], z[3], m13, m03, m01);
  const Fixed<24> m_abc = minor3(z[0], z[1], z[2], m12, m02, m01);
  value = estimate(sum(sum(multiply(lift[1], m_acd), multiply(lift[0], m_bcd), -1.0),
                       sum(multiply(lift[3], m_abc), multiply(lift[2], m_abd), -1.0), 1.0));
  return true;
}

}  // namespace tetmesh::predicates
