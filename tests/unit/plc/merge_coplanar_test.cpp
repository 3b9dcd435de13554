#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "plc/merge_coplanar.h"
#include "plc/plc.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::plc {
namespace {

MeshData surface(std::vector<double> points, const std::vector<std::vector<int>>& polygons,
                 std::vector<int> markers = {}) {
  MeshData m;
  m.points = std::move(points);
  for (const auto& p : polygons) m.facets.push_back(Facet{{p}, {}});
  m.facet_markers = std::move(markers);
  return m;
}

std::vector<double> cube_points() {
  std::vector<double> pts;
  for (int i = 0; i < 8; ++i) {
    pts.push_back(i & 1);
    pts.push_back(i >> 1 & 1);
    pts.push_back(i >> 2 & 1);
  }
  return pts;
}

// The unit cube as 12 triangles (each square face cut along a diagonal), as STL files have it.
std::vector<std::vector<int>> cube_triangles() {
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  std::vector<std::vector<int>> tris;
  for (const auto& q : quads) {
    tris.push_back({q[0], q[1], q[2]});
    tris.push_back({q[0], q[2], q[3]});
  }
  return tris;
}

double volume(const MeshData& m) {
  double total = 0;
  for (std::size_t t = 0; t < m.num_tets(); ++t) {
    const double* p[4];
    for (int k = 0; k < 4; ++k) p[k] = &m.points[3 * static_cast<std::size_t>(m.tets[4 * t + k])];
    double u[3], v[3], w[3];
    for (int k = 0; k < 3; ++k) {
      u[k] = p[1][k] - p[0][k];
      v[k] = p[2][k] - p[0][k];
      w[k] = p[3][k] - p[0][k];
    }
    total += (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
              u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
  }
  return total;
}

TEST(MergeCoplanar, TriangulatedCubeBecomesSixFacetsWithTwelveSegments) {
  Options o;
  Plc p = build_plc(surface(cube_points(), cube_triangles()), o);
  ASSERT_EQ(p.facets.size(), 12u);
  ASSERT_EQ(p.segments.size(), 18u);
  EXPECT_EQ(merge_coplanar_facets(p), 6u);
  EXPECT_EQ(p.facets.size(), 6u);
  EXPECT_EQ(p.segments.size(), 12u);  // the six diagonals are gone
}

TEST(MergeCoplanar, DifferentMarkersStayApart) {
  Options o;
  std::vector<int> markers(12);
  for (int i = 0; i < 12; ++i) markers[static_cast<std::size_t>(i)] = i;  // all distinct
  Plc p = build_plc(surface(cube_points(), cube_triangles(), markers), o);
  EXPECT_EQ(merge_coplanar_facets(p), 0u);
  EXPECT_EQ(p.segments.size(), 18u);
}

// A cube with a slot cut into its top face: the four top quads around the slot's mouth are
// coplanar and merge, and the mouth must stay open (a hole of the merged facet), or the slot
// would be sealed and its volume meshed.
TEST(MergeCoplanar, SlotMouthStaysOpen) {
  std::vector<double> pts = cube_points();
  const double slot[8][3] = {{0.4, 0.25, 0.5}, {0.6, 0.25, 0.5}, {0.6, 0.75, 0.5},
                             {0.4, 0.75, 0.5}, {0.4, 0.25, 1},   {0.6, 0.25, 1},
                             {0.6, 0.75, 1},   {0.4, 0.75, 1}};
  for (const auto& q : slot) pts.insert(pts.end(), q, q + 3);
  // Bottom and four sides of the cube; the top split into four quads around the mouth
  // 12-13-14-15; the slot's bottom and four walls.
  std::vector<std::vector<int>> polys = {
      {0, 2, 3, 1},     {0, 1, 5, 4},     {2, 6, 7, 3},     {0, 4, 6, 2},    {1, 3, 7, 5},
      {4, 5, 13, 12},   {5, 7, 14, 13},   {7, 6, 15, 14},   {6, 4, 12, 15},  {8, 9, 10, 11},
      {8, 12, 13, 9},   {9, 13, 14, 10},  {10, 14, 15, 11}, {11, 15, 12, 8}};
  const MeshData in = surface(pts, polys);
  for (const char* sw : {"pQ", "pQM"}) {
    SCOPED_TRACE(sw);
    const MeshData out = tetrahedralize(sw, in);
    EXPECT_NEAR(volume(out), 1.0 - 0.2 * 0.5 * 0.5, 1e-12);
  }
  Options o;
  Plc p = build_plc(in, o);
  EXPECT_EQ(merge_coplanar_facets(p), 3u);
  std::size_t holes = 0;
  for (const auto& f : p.facets) holes += f.holes.size() / 3;
  EXPECT_EQ(holes, 1u);
}

TEST(MergeCoplanar, MergedAndUnmergedMeshesHaveTheSameVolume) {
  const MeshData in = surface(cube_points(), cube_triangles());
  const MeshData merged = tetrahedralize("pQ", in);
  const MeshData apart = tetrahedralize("pQM", in);
  EXPECT_NEAR(volume(merged), 1.0, 1e-14);
  EXPECT_NEAR(volume(apart), 1.0, 1e-14);
  // Merged, the faces may take the diagonals the tetrahedralization has: no Steiner point.
  // Apart (-M), the input's diagonals are segments, and where the symbolic perturbation chose
  // the other diagonal, recovery splits them.
  EXPECT_EQ(merged.num_points(), 8u);
  EXPECT_EQ(merged.num_trifaces(), 12u);
  EXPECT_GE(apart.num_trifaces(), 12u);
}

}  // namespace
}  // namespace tetmesh::plc

namespace tetmesh::plc {
namespace {

// Regression: with nothing to merge, the facets must come back unchanged (they were once
// returned moved-from, i.e. empty, and every such PLC lost its boundary).
TEST(MergeCoplanar, NothingToMergeKeepsEveryFacet) {
  std::vector<std::vector<int>> quads = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                         {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  Options o;
  Plc p = build_plc(surface(cube_points(), quads), o);
  EXPECT_EQ(merge_coplanar_facets(p), 0u);
  ASSERT_EQ(p.facets.size(), 6u);
  for (std::size_t f = 0; f < 6; ++f) EXPECT_EQ(p.facets[f].polygons[0].size(), 4u);
  EXPECT_EQ(p.segments.size(), 12u);
}

// A point listed in the file but in no facet, lying inside the bottom face: it becomes a point
// of that facet (else the face's triangles could never be mesh faces).
TEST(LoosePoints, PointInsideAFacetJoinsIt) {
  std::vector<double> pts = cube_points();
  pts.insert(pts.end(), {0.3, 0.6, 0.0});
  std::vector<std::vector<int>> quads = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                         {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  const MeshData out = tetrahedralize("pQ", surface(pts, quads));
  EXPECT_NEAR(volume(out), 1.0, 1e-14);
  EXPECT_EQ(out.num_points(), 9u);
  EXPECT_EQ(out.num_trifaces(), 14u);  // the bottom face is now 4 triangles around the point
}

}  // namespace
}  // namespace tetmesh::plc
