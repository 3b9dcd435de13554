#include "cdt/split_beside_vertex.h"

#include <gtest/gtest.h>

#include <cmath>

#include "plc/projection.h"

namespace tetmesh::cdt {
namespace {

const double kUlp = std::ldexp(1.0, -52);  // of 1

// Segment (0,1,0)-(1,1+3u,0) passes half an ulp below v = (0.5, 1+2u, 0) (u = ulp of 1).
TEST(SplitBesideVertex, ReflectionAcrossTheSegmentComesFirst) {
  const double a[3] = {0, 1, 0}, b[3] = {1, 1 + 3 * kUlp, 0}, v[3] = {0.5, 1 + 2 * kUlp, 0};
  const std::vector<Point3> c = split_points_beside(v, a, b, a, b);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c[0], (Point3{0.5, 1 + kUlp, 0}));
  for (const Point3& x : c) EXPECT_NE(x, (Point3{v[0], v[1], v[2]}));
}

// Subsegment p-q runs along the grid line y = 1+2u through v: v is exactly inside it, so no
// candidate may keep v on p-c or c-q (those on the line y = 1+2u, z = 0 are left out).
TEST(SplitBesideVertex, CandidatesLeaveTheVertexOffBothHalves) {
  const double a[3] = {0, 1, 0}, b[3] = {1, 1 + 3 * kUlp, 0}, v[3] = {0.5, 1 + 2 * kUlp, 0};
  const double p[3] = {std::nextafter(0.5, 0.0), v[1], 0};
  const double q[3] = {std::nextafter(0.5, 1.0), v[1], 0};
  ASSERT_TRUE(plc::collinear_3d(p, q, v) && plc::strictly_between(p, q, v));
  const std::vector<Point3> c = split_points_beside(v, a, b, p, q);
  ASSERT_FALSE(c.empty());
  EXPECT_EQ(c[0], (Point3{0.5, 1 + kUlp, 0}));
  for (const Point3& x : c) {
    const bool on_first = plc::collinear_3d(p, x.data(), v) && plc::strictly_between(p, x.data(), v);
    const bool on_second = plc::collinear_3d(x.data(), q, v) && plc::strictly_between(x.data(), q, v);
    EXPECT_FALSE(on_first || on_second) << x[0] << " " << x[1] << " " << x[2];
    EXPECT_FALSE(x[1] == v[1] && x[2] == 0);  // on the line through p, v, q
  }
}

}  // namespace
}  // namespace tetmesh::cdt
