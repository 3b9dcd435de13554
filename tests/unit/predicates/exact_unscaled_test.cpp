// The stack-buffer exact stages (exact_unscaled.h) return the very double of the general exact
// evaluation: on degenerate grid inputs (the case they are there for), on near-degenerate
// random doubles whose differences are not exact (insphere's arena path), and they decline
// what needs scaling.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "predicates/exact_predicates.h"
#include "predicates/exact_unscaled.h"

namespace tetmesh::predicates {
namespace {

bool same_double(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

// Coordinates on a grid of spacing `step` near `base` (exact differences), or with `noise`,
// random doubles of mixed signs and magnitudes (two-part differences).
struct Coordinates {
  std::mt19937_64 rng;
  double base, step;
  int span;
  bool noise = false;
  double next() {
    if (noise) {
      std::uniform_real_distribution<double> u(-1, 1);
      return std::ldexp(u(rng), std::uniform_int_distribution<int>(-30, 30)(rng));
    }
    std::uniform_int_distribution<int> pick(-span, span);
    return base + step * pick(rng);
  }
};

struct Counts {
  int taken = 0, zero = 0, nonzero = 0;
};

template <int N, int D, class Degenerate, class Fast, class General>
Counts compare(Coordinates g, Degenerate degenerate, Fast fast, General general) {
  Counts counts;
  for (int i = 0; i < 20000; ++i) {
    double p[N][D];
    for (auto& q : p)
      for (double& x : q) x = g.next();
    if (i % 2 == 0) degenerate(p);
    double value = 12345;
    if (!fast(p, value)) continue;
    ++counts.taken;
    const double expected = general(p);
    (expected == 0 ? counts.zero : counts.nonzero) += 1;
    EXPECT_TRUE(same_double(value, expected)) << value << " vs " << expected << " at " << i;
    if (!same_double(value, expected)) break;
  }
  return counts;
}

template <int N, int D, class Degenerate, class Fast, class General>
void expect_same(Degenerate degenerate, Fast fast, General general) {
  const Counts grid =
      compare<N, D>(Coordinates{std::mt19937_64(N * 10 + D), 0.75, 0x1p-24, 5}, degenerate, fast,
                    general);
  EXPECT_EQ(grid.taken, 20000);
  EXPECT_GT(grid.zero, 9000);
  EXPECT_GT(grid.nonzero, 5000);
  Coordinates noisy{std::mt19937_64(N * 10 + D + 1), 0, 0, 0};
  noisy.noise = true;
  const Counts random = compare<N, D>(noisy, degenerate, fast, general);
  EXPECT_EQ(random.taken, 20000);
}

TEST(ExactUnscaled, Orient2dMatchesTheGeneralEvaluation) {
  expect_same<3, 2>(
      [](double (&p)[3][2]) {  // c = 2 b - a: collinear (exact on the grid)
        for (int k = 0; k < 2; ++k) p[2][k] = 2 * p[1][k] - p[0][k];
      },
      [](double (&p)[3][2], double& v) { return orient2d_exact_unscaled(p[0], p[1], p[2], v); },
      [](double (&p)[3][2]) { return orient2d_exact_general(p[0], p[1], p[2]); });
}

TEST(ExactUnscaled, Orient3dMatchesTheGeneralEvaluation) {
  expect_same<4, 3>(
      [](double (&p)[4][3]) {  // d = b + c - a: coplanar
        for (int k = 0; k < 3; ++k) p[3][k] = p[1][k] + p[2][k] - p[0][k];
      },
      [](double (&p)[4][3], double& v) {
        return orient3d_exact_unscaled(p[0], p[1], p[2], p[3], v);
      },
      [](double (&p)[4][3]) { return orient3d_exact_general(p[0], p[1], p[2], p[3]); });
}

TEST(ExactUnscaled, IncircleMatchesTheGeneralEvaluation) {
  expect_same<4, 2>(
      [](double (&p)[4][2]) {  // the corners of an axis-aligned rectangle: cocircular
        p[2][0] = p[1][0];
        p[2][1] = p[0][1];
        p[3][0] = p[0][0];
        p[3][1] = p[1][1];
      },
      [](double (&p)[4][2], double& v) {
        return incircle_exact_unscaled(p[0], p[1], p[2], p[3], v);
      },
      [](double (&p)[4][2]) { return incircle_exact_general(p[0], p[1], p[2], p[3]); });
}

TEST(ExactUnscaled, InsphereMatchesTheGeneralEvaluation) {
  expect_same<5, 3>(
      [](double (&p)[5][3]) {  // five corners of an axis-aligned box: cospherical
        p[2][0] = p[0][0], p[2][1] = p[1][1], p[2][2] = p[0][2];
        p[3][0] = p[1][0], p[3][1] = p[0][1], p[3][2] = p[1][2];
        p[4][0] = p[1][0], p[4][1] = p[1][1], p[4][2] = p[0][2];
      },
      [](double (&p)[5][3], double& v) {
        return insphere_exact_unscaled(p[0], p[1], p[2], p[3], p[4], v);
      },
      [](double (&p)[5][3]) { return insphere_exact_general(p[0], p[1], p[2], p[3], p[4]); });
}

TEST(ExactUnscaled, InsphereOfRoundedSpherePointsMatchesTheGeneralEvaluation) {
  // Five points of a sphere, rounded to doubles: nearly cospherical, with two-part differences
  // (sphere.smesh's case, the arena path).
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  int positive = 0, negative = 0;
  for (int i = 0; i < 4000; ++i) {
    const double centre[3] = {u(rng) * 10, u(rng) * 10, u(rng) * 10};
    const double radius = 0.5 + u(rng) * 0.25;
    double p[5][3];
    for (auto& q : p) {
      double d[3] = {u(rng), u(rng), u(rng)};
      const double len = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      for (int k = 0; k < 3; ++k) q[k] = centre[k] + radius * d[k] / len;
    }
    double value = 12345;
    ASSERT_TRUE(insphere_exact_unscaled(p[0], p[1], p[2], p[3], p[4], value));
    const double expected = insphere_exact_general(p[0], p[1], p[2], p[3], p[4]);
    ASSERT_TRUE(same_double(value, expected)) << value << " vs " << expected << " at " << i;
    positive += expected > 0;
    negative += expected < 0;
  }
  EXPECT_GT(positive, 1000);
  EXPECT_GT(negative, 1000);
}

TEST(ExactUnscaled, DeclinesWhatNeedsScalingAndTheExactStagesStillAgree) {
  double value = 12345;
  const double p[2] = {1e200, 0}, q[2] = {1e200, 1}, r[2] = {1e200 + 1e184, 2}, s[2] = {0, 0};
  EXPECT_FALSE(incircle_exact_unscaled(p, q, r, s, value));
  EXPECT_EQ(value, 12345);
  EXPECT_TRUE(same_double(incircle_exact(p, q, r, s), incircle_exact_general(p, q, r, s)));
  const double a[3] = {1, 0, 0}, b[3] = {0, 1, 0}, c[3] = {0, 0, 1e-250}, d[3] = {0, 0, 0};
  EXPECT_FALSE(orient3d_exact_unscaled(a, b, c, d, value));  // 1e-250 is below the window
  EXPECT_GT(orient3d_exact(a, b, c, d), 0);
  const double e[3] = {0.1, 0.2, 0.3}, f[3] = {-0.7, 1, 0}, g[3] = {1e-7, 0, 0};
  value = 12345;  // 1 - 1e-7 is not a double: two-part differences, the arena path
  EXPECT_TRUE(insphere_exact_unscaled(a, b, e, f, g, value));
  EXPECT_TRUE(same_double(value, insphere_exact_general(a, b, e, f, g)));
  EXPECT_TRUE(same_double(insphere_exact(a, b, e, f, g), insphere_exact_general(a, b, e, f, g)));
}

TEST(ExactUnscaled, AxisPlanesAndRepeatedPointsAreExactZerosLikeTheGeneralEvaluation) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-2, 2);
  for (int i = 0; i < 3000; ++i) {
    double p[4][3];
    for (auto& q : p)
      for (double& x : q) x = u(rng);
    const int k = i % 3;
    for (auto& q : p) q[k] = i % 2 ? -0.0 : p[0][k];  // a plane x_k = const (-0 and 0 too)
    if (i % 4 == 1) p[2][k] = 0.0;  // +0 among -0
    EXPECT_TRUE(same_double(orient3d_exact(p[0], p[1], p[2], p[3]),
                            orient3d_exact_general(p[0], p[1], p[2], p[3])));
    EXPECT_TRUE(same_double(orient2d_exact(p[0], p[1], p[2]), orient2d_exact_general(p[0], p[1], p[2])));
    if (HasFailure()) break;
  }
  for (int i = 0; i < 3000; ++i) {  // two of the points the same
    double p[4][3];
    for (auto& q : p)
      for (double& x : q) x = u(rng);
    const int from = i % 4, to = (i / 4) % 4;
    for (int k = 0; k < 3; ++k) p[to][k] = p[from][k];
    if (i % 7 == 0) p[to][1] = -0.0, p[from][1] = 0.0;  // -0 and +0 are the same coordinate
    EXPECT_TRUE(same_double(orient3d_exact(p[0], p[1], p[2], p[3]),
                            orient3d_exact_general(p[0], p[1], p[2], p[3])));
    EXPECT_TRUE(same_double(orient2d_exact(p[0], p[1], p[2]), orient2d_exact_general(p[0], p[1], p[2])));
    if (HasFailure()) break;
  }
  const double a[3] = {0.5, 1, 7}, b[3] = {0.5, -3, 1e-9}, c[3] = {0.5, 2, 2}, d[3] = {0.5, 0, 0};
  EXPECT_EQ(orient3d_exact(a, b, c, d), 0.0);
  const double e[3] = {0.5 + 0x1p-52, 0, 0};  // off the plane x = 0.5 by one ulp
  EXPECT_NE(orient3d_exact(a, b, c, e), 0.0);
}

TEST(ExactUnscaled, AgreesAtTheEdgesOfTheUnscaledWindow) {
  // Magnitudes either side of the quick range [2^-100, 2^190) and of the expansion window.
  const double values[] = {0,         0x1p-101,  0x1p-100, 0x1.8p-100, 0x1p-214, 0x1p-215,
                           0x1.8p188, 0x1.fp189, 0x1p190,  -0x1p-100,  1,        -3};
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> pick(0, sizeof values / sizeof values[0] - 1);
  for (int i = 0; i < 20000; ++i) {
    double p[5][3];
    for (auto& q : p)
      for (double& x : q) x = values[pick(rng)];
    EXPECT_TRUE(same_double(orient3d_exact(p[0], p[1], p[2], p[3]),
                            orient3d_exact_general(p[0], p[1], p[2], p[3])));
    EXPECT_TRUE(same_double(orient2d_exact(p[0], p[1], p[2]), orient2d_exact_general(p[0], p[1], p[2])));
    EXPECT_TRUE(same_double(incircle_exact(p[0], p[1], p[2], p[3]),
                            incircle_exact_general(p[0], p[1], p[2], p[3])));
    EXPECT_TRUE(same_double(insphere_exact(p[0], p[1], p[2], p[3], p[4]),
                            insphere_exact_general(p[0], p[1], p[2], p[3], p[4])));
    if (HasFailure()) break;
  }
}

}  // namespace
}  // namespace tetmesh::predicates
