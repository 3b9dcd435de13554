#include "report/tet_quality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "report/quality_report.h"

using tetmesh::MeshData;
using tetmesh::report::tet_quality;
using tetmesh::report::TetQuality;

namespace {
constexpr double kDeg = 180.0 / M_PI;

TetQuality of(const double (&c)[4][3]) {
  const double* p[4] = {c[0], c[1], c[2], c[3]};
  return tet_quality(p);
}
}  // namespace

TEST(TetQuality, RegularTetrahedron) {
  const double c[4][3] = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  const TetQuality q = of(c);
  EXPECT_NEAR(q.volume, 8.0 / 3.0, 1e-12);
  EXPECT_NEAR(q.shortest_edge, 2 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(q.radius_edge_ratio, std::sqrt(6.0) / 4, 1e-12);
  for (double a : q.dihedrals) EXPECT_NEAR(a, std::acos(1.0 / 3.0) * kDeg, 1e-9);
  EXPECT_NEAR(q.aspect_ratio, std::sqrt(6.0), 1e-12);
}

TEST(TetQuality, CornerTetHasRightAnglesAtTheCorner) {
  const double c[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const TetQuality q = of(c);
  EXPECT_NEAR(q.volume, 1.0 / 6.0, 1e-15);
  EXPECT_EQ(q.shortest_edge, 1.0);
  EXPECT_NEAR(q.longest_edge, std::sqrt(2.0), 1e-15);
  // Circumcentre (1/2, 1/2, 1/2), radius sqrt(3)/2.
  EXPECT_NEAR(q.radius_edge_ratio, std::sqrt(3.0) / 2, 1e-12);
  // Edges (0,1) (0,2) (0,3) meet the corner: 90 degrees; the others acos(1/sqrt 3).
  for (int e = 0; e < 3; ++e) EXPECT_NEAR(q.dihedrals[e], 90.0, 1e-9) << e;
  for (int e = 3; e < 6; ++e)
    EXPECT_NEAR(q.dihedrals[e], std::acos(1 / std::sqrt(3.0)) * kDeg, 1e-9);
  EXPECT_NEAR(q.min_dihedral, 54.735610317245346, 1e-9);
  EXPECT_NEAR(q.max_dihedral, 90.0, 1e-9);
}

TEST(TetQuality, OrientationDoesNotMatter) {
  const double c[4][3] = {{0, 0, 0}, {3, 0, 0}, {0, 1, 0}, {0.2, 0.1, 2}};
  const double d[4][3] = {{3, 0, 0}, {0, 0, 0}, {0, 1, 0}, {0.2, 0.1, 2}};  // inverted
  const TetQuality a = of(c), b = of(d);
  EXPECT_DOUBLE_EQ(a.volume, b.volume);
  EXPECT_DOUBLE_EQ(a.radius_edge_ratio, b.radius_edge_ratio);
  EXPECT_NEAR(a.min_dihedral, b.min_dihedral, 1e-12);
  EXPECT_NEAR(a.max_dihedral, b.max_dihedral, 1e-12);
  EXPECT_GT(a.volume, 0);
}

TEST(TetQuality, FlatTetIsInfinitelyBad) {
  const double c[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const TetQuality q = of(c);
  EXPECT_EQ(q.volume, 0.0);
  EXPECT_EQ(q.radius_edge_ratio, std::numeric_limits<double>::infinity());
  EXPECT_EQ(q.aspect_ratio, std::numeric_limits<double>::infinity());
  EXPECT_NEAR(q.min_dihedral, 0.0, 1e-9);
  EXPECT_NEAR(q.max_dihedral, 180.0, 1e-9);
}

TEST(TetQuality, SecondOrderMeshUsesTheFirstFourCorners) {
  MeshData m;
  m.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 9, 9, 9};
  m.corners_per_tet = 10;
  m.tets = {0, 1, 2, 3, 4, 4, 4, 4, 4, 4};
  const TetQuality q = tet_quality(m, 0);
  EXPECT_NEAR(q.volume, 1.0 / 6.0, 1e-15);
  EXPECT_NEAR(q.radius_edge_ratio, std::sqrt(3.0) / 2, 1e-12);
}

// The -V report is built from the per-tet measures: its extremes are theirs, bit for bit.
TEST(TetQuality, ReportExtremesAreThePerTetExtremes) {
  MeshData m;
  m.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1, 0.3, 0.2, -2};
  m.tets = {0, 1, 2, 3, 1, 2, 3, 4, 0, 2, 1, 5};
  const auto s = tetmesh::report::quality_stats(m);
  double min_v = 1e300, max_d = 0, min_e = 1e300;
  for (std::size_t t = 0; t < 3; ++t) {
    const TetQuality q = tet_quality(m, t);
    min_v = std::min(min_v, q.volume);
    max_d = std::max(max_d, q.max_dihedral);
    min_e = std::min(min_e, q.shortest_edge);
  }
  EXPECT_EQ(s.min_volume, min_v);
  EXPECT_EQ(s.max_dihedral, max_d);
  EXPECT_EQ(s.min_edge, min_e);
}
