// The compensated stage (compensated.h) on inputs the filter cannot decide: nearly cocircular
// and nearly cospherical points with two-part differences. When it decides it must give the
// exact evaluation's sign, and it must decide most of them; exactly cocircular / cospherical
// points (determinant 0) must be left to the exact evaluation, since any answer would be wrong
// there; the full predicates keep the exact sign.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "predicates/compensated.h"
#include "predicates/error_bounds.h"
#include "predicates/exact_predicates.h"
#include "predicates/predicates.h"

namespace tetmesh::predicates {
namespace {

int sgn(double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

// The filters' permanents (incircle.cpp, insphere.cpp): the same trees over magnitudes.
double incircle_permanent(const double* a, const double* b, const double* c, const double* d) {
  const double* p[3] = {a, b, c};
  double x[3], y[3], lift[3];
  for (int i = 0; i < 3; ++i) {
    x[i] = p[i][0] - d[0];
    y[i] = p[i][1] - d[1];
    lift[i] = x[i] * x[i] + y[i] * y[i];
  }
  auto pm = [&](int i, int j) { return std::fabs(x[i] * y[j]) + std::fabs(y[i] * x[j]); };
  return lift[0] * pm(1, 2) + lift[1] * pm(2, 0) + lift[2] * pm(0, 1);
}

double insphere_permanent(const double* const (&p)[5]) {
  double x[4], y[4], z[4], lift[4];
  for (int i = 0; i < 4; ++i) {
    x[i] = p[i][0] - p[4][0];
    y[i] = p[i][1] - p[4][1];
    z[i] = p[i][2] - p[4][2];
    lift[i] = (x[i] * x[i] + y[i] * y[i]) + z[i] * z[i];
  }
  auto pm = [&](int i, int j) { return std::fabs(x[i] * y[j]) + std::fabs(x[j] * y[i]); };
  auto pminor = [&](int q, int r, int s) {
    return (std::fabs(z[q]) * pm(r, s) + std::fabs(z[r]) * pm(q, s)) + std::fabs(z[s]) * pm(q, r);
  };
  return (lift[1] * pminor(0, 2, 3) + lift[0] * pminor(1, 2, 3)) +
         (lift[3] * pminor(0, 1, 2) + lift[2] * pminor(0, 1, 3));
}

// Points of a circle / sphere of radius r around c rounded to doubles, the last one moved
// `ulps` steps of 2^-52 r along its radius: nearly cocircular / cospherical, the sign set by
// the rounding of the coordinates or the push.
template <int N, int D>
void rounded_points(std::mt19937_64& rng, int ulps, double (&p)[N][D]) {
  std::uniform_real_distribution<double> u(-1, 1);
  double centre[D], radius = 0.5 + 0.25 * u(rng);
  for (double& x : centre) x = 10 * u(rng);
  for (int i = 0; i < N; ++i) {
    double dir[D], len = 0;
    for (double& x : dir) {
      x = u(rng);
      len += x * x;
    }
    len = std::sqrt(len);
    const double r = i == N - 1 ? radius * (1 + ulps * 0x1p-52) : radius;
    for (int k = 0; k < D; ++k) p[i][k] = centre[k] + r * dir[k] / len;
  }
}

// Counts the inputs the filter leaves open (|det| within its bound) and how many of those the
// compensated stage decides.
struct Counts {
  int open = 0, decided = 0;
};

TEST(CompensatedPredicates, NearlyCocircularPointsGetTheExactSign) {
  std::mt19937_64 rng(21);
  Counts counts;
  for (int i = 0; i < 20000; ++i) {
    double p[4][2];
    rounded_points(rng, i % 7 - 3, p);
    const double permanent = incircle_permanent(p[0], p[1], p[2], p[3]);
    double value = 12345;
    const bool decided = incircle_compensated(p[0], p[1], p[2], p[3], permanent, value);
    const double exact = incircle_exact_general(p[0], p[1], p[2], p[3]);
    if (decided) {
      ASSERT_EQ(sgn(value), sgn(exact)) << i;
    }
    ASSERT_EQ(sgn(incircle(p[0], p[1], p[2], p[3])), sgn(exact)) << i;
    if (std::fabs(exact) <= kIncircleBound * permanent) {  // near enough for the filter to fail
      ++counts.open;
      counts.decided += decided;
    }
  }
  EXPECT_GT(counts.open, 2000);
  EXPECT_GT(counts.decided, counts.open * 9 / 10);
}

TEST(CompensatedPredicates, NearlyCosphericalPointsGetTheExactSign) {
  std::mt19937_64 rng(22);
  Counts counts;
  for (int i = 0; i < 20000; ++i) {
    double q[5][3];
    rounded_points(rng, i % 7 - 3, q);
    const double* p[5] = {q[0], q[1], q[2], q[3], q[4]};
    const double permanent = insphere_permanent(p);
    double value = 12345;
    const bool decided = insphere_compensated(p[0], p[1], p[2], p[3], p[4], permanent, value);
    const double exact = insphere_exact_general(p[0], p[1], p[2], p[3], p[4]);
    if (decided) {
      ASSERT_EQ(sgn(value), sgn(exact)) << i;
    }
    ASSERT_EQ(sgn(insphere(p[0], p[1], p[2], p[3], p[4])), sgn(exact)) << i;
    if (std::fabs(exact) <= kInsphereBound * permanent) {
      ++counts.open;
      counts.decided += decided;
    }
  }
  EXPECT_GT(counts.open, 2000);
  EXPECT_GT(counts.decided, counts.open * 9 / 10);
}

// Permutations and sign changes of (x, y[, z]) share one norm, so they are exactly cocircular /
// cospherical about the origin; with x = 1 + 2^-52 and y of another magnitude their
// differences x - y are not doubles. Determinant 0: the stage must not decide.
TEST(CompensatedPredicates, ExactlyCosphericalPointsWithTwoPartDifferencesAreLeftToTheExactStage) {
  std::mt19937_64 rng(23);
  std::uniform_int_distribution<int> exponent(-40, -5);
  for (int i = 0; i < 2000; ++i) {
    const double x = 1 + 0x1p-52, y = std::ldexp(1 + 0x1p-50, exponent(rng)), z = 3 + 0x1p-51;
    const double a2[2] = {x, y}, b2[2] = {y, x}, c2[2] = {-x, y}, d2[2] = {y, -x};
    double value = 12345;
    EXPECT_FALSE(incircle_compensated(a2, b2, c2, d2, incircle_permanent(a2, b2, c2, d2), value));
    EXPECT_EQ(incircle(a2, b2, c2, d2), 0);
    const double a[3] = {x, y, z}, b[3] = {y, z, x}, c[3] = {z, x, y}, d[3] = {-x, y, z},
                 e[3] = {y, x, -z};
    const double* p[5] = {a, b, c, d, e};
    ASSERT_NE(orient3d(a, b, c, d), 0);
    EXPECT_FALSE(insphere_compensated(a, b, c, d, e, insphere_permanent(p), value));
    EXPECT_EQ(insphere(a, b, c, d, e), 0);
    EXPECT_EQ(value, 12345);
    if (HasFailure()) break;
  }
}

// e a few ulps off the unit sphere through a, b, c, d and 2^-60 off two coordinate planes, so
// that no difference 1 - e_k is a double: the filter cannot decide, the stage must, except at
// k = 0, where e is outside by 2 t^2 = 2^-119 only, far below the stage's bound.
TEST(CompensatedPredicates, PointsAnUlpOffTheSphereWithTwoPartDifferences) {
  const double t = 0x1p-60;
  const double a[3] = {1, 0, 0}, b[3] = {0, 1, 0}, c[3] = {-1, 0, 0}, d[3] = {0, 0, 1};
  for (int k = -3; k <= 3; ++k) {
    const double e[3] = {t, -1 + k * 0x1p-52, t};
    const double* p[5] = {a, b, c, d, e};
    double value = 12345;
    const bool decided = insphere_compensated(a, b, c, d, e, insphere_permanent(p), value);
    const int exact = sgn(insphere_exact_general(a, b, c, d, e));
    ASSERT_NE(exact, 0);
    EXPECT_EQ(decided, k != 0) << k;
    if (decided) {
      EXPECT_EQ(sgn(value), exact) << k;
    }
    EXPECT_EQ(sgn(insphere(a, b, c, d, e)), exact) << k;
  }
}

// Coordinates outside [2^-100, 2^190): the stages decline, the exact stage answers.
TEST(CompensatedPredicates, DeclinesOutsideTheProvenRange) {
  const double a[2] = {0x1p-120, 0}, b[2] = {0, 0x1p-120}, c[2] = {-0x1p-120, 0},
               d[2] = {0, -0x1p-120};
  double value = 12345;
  EXPECT_FALSE(incircle_compensated(a, b, c, d, incircle_permanent(a, b, c, d), value));
  EXPECT_EQ(value, 12345);
  EXPECT_EQ(incircle(a, b, c, d), 0);
}

}  // namespace
}  // namespace tetmesh::predicates
