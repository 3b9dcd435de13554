// The short exact stage (exact_differences.h) returns the very double of the general exact
// evaluation, on the degenerate inputs it exists for and on near-degenerate ones, and declines
// when a coordinate difference is not exact.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

#include "predicates/exact_differences.h"
#include "predicates/exact_predicates.h"

namespace tetmesh::predicates {
namespace {

bool same_double(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

// Points on a grid of spacing 2^-k near `base`: differences of such coordinates are exact.
struct GridPoints {
  std::mt19937_64 rng{12345};
  double base;
  double step;
  int span;
  double coordinate() {
    std::uniform_int_distribution<int> pick(-span, span);
    return base + step * pick(rng);
  }
};

TEST(ExactDifferences, Orient2dMatchesTheGeneralEvaluation) {
  GridPoints g{std::mt19937_64(1), 0.75, 0x1p-20, 6};
  int taken = 0, zero = 0;
  for (int i = 0; i < 20000; ++i) {
    double p[3][2];
    for (auto& q : p)
      for (double& x : q) x = g.coordinate();
    if (i % 3 == 0) {  // exactly collinear: c = a + 2 (b - a) on the grid
      p[2][0] = p[0][0] + 2 * (p[1][0] - p[0][0]);
      p[2][1] = p[0][1] + 2 * (p[1][1] - p[0][1]);
    }
    double fast = 12345;
    if (!orient2d_exact_differences(p[0], p[1], p[2], fast)) continue;
    ++taken;
    const double general = orient2d_exact_general(p[0], p[1], p[2]);
    zero += general == 0;
    ASSERT_TRUE(same_double(fast, general)) << fast << " vs " << general << " at " << i;
  }
  EXPECT_GT(taken, 19000);
  EXPECT_GT(zero, 6000);
}

TEST(ExactDifferences, Orient3dMatchesTheGeneralEvaluation) {
  GridPoints g{std::mt19937_64(2), -1.5, 0x1p-30, 5};
  int taken = 0, zero = 0, nonzero = 0;
  for (int i = 0; i < 20000; ++i) {
    double p[4][3];
    for (auto& q : p)
      for (double& x : q) x = g.coordinate();
    if (i % 2 == 0) {  // d in the plane of a, b, c: d = a + (b - a) + (c - a)
      for (int k = 0; k < 3; ++k) p[3][k] = p[1][k] + p[2][k] - p[0][k];
    }
    if (i % 5 == 0) p[3][2] = p[0][2] = p[1][2] = p[2][2];  // a plane z = const
    double fast = 12345;
    if (!orient3d_exact_differences(p[0], p[1], p[2], p[3], fast)) continue;
    ++taken;
    const double general = orient3d_exact_general(p[0], p[1], p[2], p[3]);
    (general == 0 ? zero : nonzero) += 1;
    ASSERT_TRUE(same_double(fast, general)) << fast << " vs " << general << " at " << i;
  }
  EXPECT_GT(taken, 19000);
  EXPECT_GT(zero, 8000);
  EXPECT_GT(nonzero, 5000);
}

TEST(ExactDifferences, IncircleMatchesTheGeneralEvaluation) {
  GridPoints g{std::mt19937_64(3), 3.0, 0x1p-24, 4};
  int taken = 0, zero = 0, nonzero = 0;
  for (int i = 0; i < 20000; ++i) {
    double p[4][2];
    for (auto& q : p)
      for (double& x : q) x = g.coordinate();
    if (i % 2 == 0) {  // four corners of a rectangle: cocircular
      p[2][0] = p[1][0];
      p[2][1] = p[0][1];
      p[3][0] = p[0][0];
      p[3][1] = p[1][1];
    }
    double fast = 12345;
    if (!incircle_exact_differences(p[0], p[1], p[2], p[3], fast)) continue;
    ++taken;
    const double general = incircle_exact_general(p[0], p[1], p[2], p[3]);
    (general == 0 ? zero : nonzero) += 1;
    ASSERT_TRUE(same_double(fast, general)) << fast << " vs " << general << " at " << i;
  }
  EXPECT_GT(taken, 19000);
  EXPECT_GT(zero, 8000);
  EXPECT_GT(nonzero, 5000);
}

TEST(ExactDifferences, DeclinesInexactDifferencesAndAnswersTheSameThroughTheExactStage) {
  // 1 - 1e-30 is not a double: the general evaluation has to run, and the exact stage agrees.
  const double a[3] = {1, 0, 0}, b[3] = {0, 1, 0}, c[3] = {0, 0, 1}, d[3] = {1e-30, 0, 0};
  double value = 12345;
  EXPECT_FALSE(orient3d_exact_differences(a, b, c, d, value));
  EXPECT_EQ(value, 12345);
  EXPECT_TRUE(same_double(orient3d_exact(a, b, c, d), orient3d_exact_general(a, b, c, d)));
  EXPECT_GT(orient3d_exact(a, b, c, d), 0);  // d on the origin side of the plane x + y + z = 1
  const double u[2] = {0.1, 0.7}, v[2] = {-0.3, 1e-300}, w[2] = {5, -2};
  EXPECT_FALSE(orient2d_exact_differences(u, v, w, value));
  const double p[2] = {1e200, 0}, q[2] = {1e200, 1}, r[2] = {1e200 + 1e184, 2}, s[2] = {0, 0};
  EXPECT_FALSE(incircle_exact_differences(p, q, r, s, value));  // needs scaling anyway
}

}  // namespace
}  // namespace tetmesh::predicates
