// Compensated stage of incircle and insphere (compensated.h). Our own derivation, in the
// notation of error_bounds.h (u = 2^-53).
//
// Each node N of the expression tree (the filter's, leaves the coordinate differences) carries
// a head h_N (the rounded value the filter computes) and an estimate e_N of what it misses:
//   leaf a - b:  h = fl(a - b), e = the exact tail (two_diff)
//   A +- B:  h = fl(h_A +- h_B), d its exact rounding error (two_sum),
//            e = fl(fl(e_A +- e_B) + d)
//   A * B:   h = fl(h_A h_B), d = h_A h_B - h exactly (fma),
//            e = fl(fl(fl(h_A e_B) + fl(e_A h_B)) + d)
// Let V_N be N's exact value, r_N = V_N - h_N - e_N, and pi_N the permanent of N's subtree over
// the rounded leaves (leaves |h|, sums pi_A + pi_B, products pi_A pi_B; at the root it is the
// sum P~ of the monomials' magnitudes). Claim, by induction from the leaves:
//   |h_N| <= (1 + k u) pi_N,  |e_N| <= c_N u pi_N,  |r_N| <= rho_N u^2 pi_N,
// with small k (below 20 here) and, leaving out factors 1 + O(u) (they move the totals below
// by a fraction of u, far inside the slack of the constants):
//   leaf:     c = 1, rho = 0 (|tail| <= u |h| / (1 - u))
//   sum:      c = max(c_A, c_B) + 1,   rho = max(rho_A, rho_B) + 2 max(c_A, c_B) + 1
//             (r_N = r_A + r_B - (e_A + e_B)((1 + t1)(1 + t2) - 1) - d t2, |d| <= u |h_N|)
//   product:  c = c_A + c_B + 1,       rho = rho_A + rho_B + 3 (c_A + c_B) + c_A c_B + 1
//             (r_N = r_A (V_B) + r_B (h_A + e_A) + e_A e_B + [exact - fl] of e_N's three
//             roundings on the h e terms and one on d)
// incircle, lift_i * (x_p y_q - y_p x_q) summed over three: x y (c 3, rho 8), the minor (4, 15),
//   the lift (4, 15), their product (9, 71), the two sums (11, 111).
// insphere, (l1 M_acd - l0 M_bcd) + (l3 M_abc - l2 M_abd): x y (3, 8), 2x2 minor (4, 15),
//   z times it (6, 35), the 3x3 minor's two sums (8, 63), the lift (5, 24), lift * M (14, 167),
//   the pair (15, 196), the root (16, 227).
// So |V - (h + e)| <= rho u^2 P~ with rho = 111 resp. 227 (times 1 + O(u)), and
// P~ <= P_c / (1 - u)^16 for the filter's permanent P_c. The stage forms h + e exactly as
// s_hi + s_lo (two_sum, |s_lo| <= u |s_hi|) and answers sign(s_hi) when |s_hi| > fl(C P_c) with
// C = 128 u^2 (incircle) or 256 u^2 (insphere): then |h + e| >= (1 - u) |s_hi| exceeds the
// bound on |r|, so the exact determinant has s_hi's sign.
//
// Range. With every coordinate 0 or of magnitude in [2^-100, 2^190), every difference and tail
// is a multiple of 2^-152 below 2^191, so every nonzero head, error and estimate of these
// degree <= 5 trees (rounding keeps a multiple of 2^-g a multiple of 2^-g) lies in
// [2^-760, 2^962]: no underflow, no overflow, the (1 + delta) model holds and two_sum and the
// fma residuals are exact. Outside that range the stage declines. FMA contraction by the
// compiler would only remove roundings, never add any.
#include "predicates/compensated.h"

#include <cmath>

#include "predicates/error_bounds.h"
#include "predicates/expansion.h"

namespace tetmesh::predicates {
namespace {

constexpr double kIncircleCompensatedBound = 128.0 * kRoundoffUnit * kRoundoffUnit;
constexpr double kInsphereCompensatedBound = 256.0 * kRoundoffUnit * kRoundoffUnit;

// A node's rounded value and the estimate of what it misses.
struct Compensated {
  double head = 0, miss = 0;
};

Compensated difference(double a, double b) {
  Compensated r;
  two_diff(a, b, r.head, r.miss);
  return r;
}

Compensated operator+(const Compensated& a, const Compensated& b) {
  Compensated r;
  double d;
  two_sum(a.head, b.head, r.head, d);
  r.miss = (a.miss + b.miss) + d;
  return r;
}

Compensated operator-(const Compensated& a, const Compensated& b) {
  Compensated r;
  double d;
  two_diff(a.head, b.head, r.head, d);
  r.miss = (a.miss - b.miss) + d;
  return r;
}

Compensated operator*(const Compensated& a, const Compensated& b) {
  Compensated r;
  double d;
  two_product(a.head, b.head, r.head, d);
  r.miss = (a.head * b.miss + a.miss * b.head) + d;
  return r;
}

template <int N, int D>
bool within_range(const double* const (&points)[N]) {
  bool inside = true;
  for (const double* p : points) {
    for (int k = 0; k < D; ++k) {
      const double m = std::fabs(p[k]);
      inside = inside && (m == 0 || (m >= 0x1p-100 && m < 0x1p190));
    }
  }
  return inside;
}

// Decides when head + miss clears the bound (see the top of the file).
bool decide(const Compensated& root, double bound, double& value) {
  double hi, lo;
  two_sum(root.head, root.miss, hi, lo);
  if (!(std::fabs(hi) > bound)) return false;
  value = hi;
  return true;
}

}  // namespace

bool incircle_compensated(const double* a, const double* b, const double* c, const double* d,
                          double permanent, double& value) {
  const double* points[4] = {a, b, c, d};
  if (!within_range<4, 2>(points)) return false;
  Compensated x[3], y[3], lift[3];
  for (int i = 0; i < 3; ++i) {
    x[i] = difference(points[i][0], d[0]);
    y[i] = difference(points[i][1], d[1]);
    lift[i] = x[i] * x[i] + y[i] * y[i];
  }
  auto minor = [&](int p, int q) { return x[p] * y[q] - y[p] * x[q]; };
  const Compensated det =
      (lift[0] * minor(1, 2) + lift[1] * minor(2, 0)) + lift[2] * minor(0, 1);
  return decide(det, kIncircleCompensatedBound * permanent, value);
}

bool insphere_compensated(const double* a, const double* b, const double* c, const double* d,
                          const double* e, double permanent, double& value) {
  const double* points[5] = {a, b, c, d, e};
  if (!within_range<5, 3>(points)) return false;
  Compensated x[4], y[4], z[4], lift[4];
  for (int i = 0; i < 4; ++i) {
    x[i] = difference(points[i][0], e[0]);
    y[i] = difference(points[i][1], e[1]);
    z[i] = difference(points[i][2], e[2]);
    lift[i] = (x[i] * x[i] + y[i] * y[i]) + z[i] * z[i];
  }
  Compensated m[4][4];
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) m[i][j] = x[i] * y[j] - x[j] * y[i];
  // minor3 of determinants.h over the points p < q < r.
  auto minor = [&](int p, int q, int r) {
    return (z[p] * m[q][r] - z[q] * m[p][r]) + z[r] * m[p][q];
  };
  const Compensated det = (lift[1] * minor(0, 2, 3) - lift[0] * minor(1, 2, 3)) +
                          (lift[3] * minor(0, 1, 2) - lift[2] * minor(0, 1, 3));
  return decide(det, kInsphereCompensatedBound * permanent, value);
}

}  // namespace tetmesh::predicates
