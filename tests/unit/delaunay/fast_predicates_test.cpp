// The inline filters must never contradict the library's exact predicates: whenever they
// answer, the sign is the exact one. Inputs range from random to exactly degenerate, and the
// near-degenerate ones make the filters abstain (which the test also checks happens).
#include "delaunay/fast_predicates.h"

#include <gtest/gtest.h>

#include <cmath>

#include "predicates/predicates.h"
#include "unit/delaunay/point_sets.h"

namespace tetmesh::delaunay {
namespace {

int sign_of(double v) { return v > 0 ? 1 : (v < 0 ? -1 : 0); }

struct Counts {
  long answered = 0, abstained = 0;
};

// Points: random in [0,1)^3 scaled by `scale`, then the last point moved onto (or next to)
// the sphere / plane of the others when `snap` says so.
void check_points(double scale, bool snap, std::uint64_t seed, Counts& o3, Counts& is) {
  testing::Random r(seed);
  for (int trial = 0; trial < 20000; ++trial) {
    double p[5][3];
    for (auto& q : p)
      for (double& c : q) c = scale * r.uniform();
    if (snap) {
      // e = a + (b - a) * t: on an edge line, so orient3d(a,b,c,e) and many insphere are
      // degenerate or nearly so after rounding.
      const double t = r.uniform();
      for (int k = 0; k < 3; ++k) p[4][k] = p[0][k] + (p[1][k] - p[0][k]) * t;
      if (trial % 2 == 0)
        for (int k = 0; k < 3; ++k) p[3][k] = p[4][k];  // exactly repeated point
    }
    const int f3 = fast::orient3d_sign(p[0], p[1], p[2], p[4]);
    if (f3 != 0) {
      ++o3.answered;
      ASSERT_EQ(f3, sign_of(predicates::orient3d(p[0], p[1], p[2], p[4]))) << "trial " << trial;
    } else {
      ++o3.abstained;
    }
    const int fs = fast::insphere_sign(p[0], p[1], p[2], p[3], p[4]);
    if (fs != 0) {
      ++is.answered;
      ASSERT_EQ(fs, sign_of(predicates::insphere(p[0], p[1], p[2], p[3], p[4]))) << "trial " << trial;
    } else {
      ++is.abstained;
    }
  }
}

TEST(FastPredicates, AgreeWithExactOnRandomPoints) {
  for (double scale : {1.0, 1e-20, 1e25, 0x1p-120}) {
    Counts o3, is;
    check_points(scale, false, 7, o3, is);
    if (scale == 0x1p-120) {
      EXPECT_EQ(o3.answered + is.answered, 0) << "below the safe range the filters abstain";
    } else {
      EXPECT_GT(o3.answered, 19000) << scale;
      EXPECT_GT(is.answered, 19000) << scale;
    }
  }
}

TEST(FastPredicates, InsphereRangeFollowsTheLargestLift) {
  // Differences up to 2^85: lifts below 2^180, the filter answers (and agrees). Up to 2^95:
  // lifts beyond 2^180, where L^5 could overflow, so insphere abstains; orient3d (M < 2^100)
  // still answers.
  Counts o3, is;
  check_points(0x1p85, false, 5, o3, is);
  EXPECT_GT(is.answered, 19000);
  Counts o3_big, is_big;
  check_points(0x1p95, false, 5, o3_big, is_big);
  EXPECT_EQ(is_big.answered, 0);
  EXPECT_GT(o3_big.answered, 19000);
}

TEST(FastPredicates, NaNCoordinatesMakeTheFiltersAbstain) {
  // Callers reject non-finite input, but a filter must never turn NaN into a sign.
  const double nan = std::nan("");
  const double a[3] = {nan, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, d[3] = {0, 0, 1};
  const double e[3] = {0.2, 0.2, 0.2};
  EXPECT_EQ(fast::insphere_sign(a, b, c, d, e), 0);
  EXPECT_EQ(fast::insphere_sign(b, c, d, e, a), 0);
  EXPECT_EQ(fast::orient3d_sign(a, b, c, d), 0);
}

TEST(FastPredicates, AbstainOrAgreeOnDegenerateInputs) {
  Counts o3, is;
  check_points(1.0, true, 11, o3, is);
  EXPECT_GT(o3.abstained, 100);
  EXPECT_GT(is.abstained, 100);
}

TEST(FastPredicates, AbstainOnExactlyCosphericalAndCoplanar) {
  const double a[3] = {0, 0, 0}, b[3] = {1, 0, 0}, c[3] = {0, 1, 0}, d[3] = {0, 0, 1};
  const double e[3] = {1, 1, 1}, f[3] = {1, 1, 0};
  EXPECT_EQ(fast::insphere_sign(a, b, c, d, e), 0);  // all on the sphere about (.5,.5,.5)
  EXPECT_EQ(fast::orient3d_sign(a, b, c, f), 0);     // f in the plane z = 0
  EXPECT_EQ(fast::orient3d_sign(a, b, c, d), sign_of(predicates::orient3d(a, b, c, d)));
}

}  // namespace
}  // namespace tetmesh::delaunay
