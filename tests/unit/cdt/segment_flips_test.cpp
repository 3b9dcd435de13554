// Segment recovery by flips (segment_flips.h): segments that the Delaunay mesh lacks only
// because its points are cospherical come back by flips, with no Steiner point and the mesh
// still Delaunay; a segment that is no Delaunay edge is left to splitting.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <unordered_set>
#include <vector>

#include "cdt/cdt_mesh.h"
#include "cdt/recovery.h"
#include "cdt/segment_flips.h"
#include "plc_fixtures.h"
#include "predicates/predicates.h"
#include "recovery_checks.h"

namespace tetmesh::cdt {
namespace {

// Every live real tet positive and every face between two real tets locally Delaunay (plain
// insphere, exactly).
void expect_valid_and_delaunay(const CdtMesh& mesh) {
  const delaunay::TetMesh& m = mesh.tets();
  EXPECT_EQ(m.check(), "");
  std::size_t bad = 0, negative = 0;
  for (std::size_t s = 0; s < m.num_slots(); ++s) {
    const TetId t = static_cast<TetId>(s);
    if (m.is_dead(t) || m.is_ghost(t)) continue;
    const VertexId* c = m.vertices(t);
    if (predicates::orient3d(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2]),
                             mesh.point(c[3])) >= 0)
      ++negative;
    for (int f = 0; f < 4; ++f) {
      const FaceHandle across = m.neighbor(t, f);
      const TetId u = delaunay::tet_of(across);
      if (m.is_ghost(u)) continue;
      const VertexId apex = m.vertices(u)[delaunay::face_of(across)];
      if (predicates::insphere(mesh.point(c[1]), mesh.point(c[0]), mesh.point(c[2]),
                               mesh.point(c[3]), mesh.point(apex)) > 0)
        ++bad;
    }
  }
  EXPECT_EQ(negative, 0u);
  EXPECT_EQ(bad, 0u);
}

std::vector<double> grid(int n) {
  std::vector<double> pts;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) pts.insert(pts.end(), {double(x), double(y), double(z)});
  return pts;
}

// The face diagonals of the cells of a 3x3x3 grid that the mesh lacks (inside, and on the hull,
// where the flip also swaps two hull faces), made edges by flips one after the other, keeping
// those already made: each is cospherical, those made stay edges, and the mesh stays valid
// and Delaunay. Not every one comes back: where a cell is cut into five tets, its face
// diagonals need a sequence of flips through flat tets that these flips do not search.
TEST(SegmentFlips, GridFaceDiagonalsComeBackByFlips) {
  const int n = 3;
  const std::vector<double> pts = grid(n);
  CdtMesh mesh(pts);
  auto id = [&](int x, int y, int z) { return static_cast<VertexId>(x + n * (y + n * z)); };
  std::unordered_set<std::uint64_t> kept;
  std::size_t missing = 0, recovered = 0;
  SegmentFlipStats stats;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        for (const auto& d : std::vector<std::array<int, 3>>{{1, 1, 0}, {1, -1, 0}, {1, 0, 1},
                                                             {1, 0, -1}, {0, 1, 1}, {0, 1, -1}}) {
          const int x2 = x + d[0], y2 = y + d[1], z2 = z + d[2];
          if (x2 < 0 || y2 < 0 || z2 < 0 || x2 >= n || y2 >= n || z2 >= n) continue;
          const VertexId a = id(x, y, z), b = id(x2, y2, z2);
          if (mesh.find_edge(a, b)) continue;
          // The other diagonal of the same square (same midpoint), if kept, crosses a-b.
          bool crossed_kept = false;
          for (std::uint64_t k : kept) {
            const VertexId u = static_cast<VertexId>((k >> 32) - 1),
                           w = static_cast<VertexId>((k & 0xffffffffu) - 1);
            const double* pa = mesh.point(a);
            const double* pb = mesh.point(b);
            const double* pu = mesh.point(u);
            const double* pw = mesh.point(w);
            double mid_ab[3], mid_uw[3];
            for (int i = 0; i < 3; ++i) {
              mid_ab[i] = (pa[i] + pb[i]) / 2;
              mid_uw[i] = (pu[i] + pw[i]) / 2;
            }
            if (mid_ab[0] == mid_uw[0] && mid_ab[1] == mid_uw[1] && mid_ab[2] == mid_uw[2])
              crossed_kept = true;
          }
          if (crossed_kept) continue;
          ++missing;
          EXPECT_TRUE(cospherical_around(mesh, a, b) || cospherical_around(mesh, b, a));
          if (flip_in_segment(mesh, a, b, kept, 64, stats)) {
            ++recovered;
            kept.insert(edge_key(a, b));
          }
          for (std::uint64_t k : kept)
            EXPECT_TRUE(mesh.find_edge(static_cast<VertexId>((k >> 32) - 1),
                                       static_cast<VertexId>((k & 0xffffffffu) - 1)));
        }
  EXPECT_GT(missing, 10u);
  EXPECT_GT(recovered, missing / 3);
  EXPECT_GT(stats.edge_removals, 0u);
  expect_valid_and_delaunay(mesh);
}

// A pair whose every sphere holds a grid point: no Delaunay-keeping flip makes it an edge, and
// the mesh is left valid and Delaunay.
TEST(SegmentFlips, NonDelaunayPairIsLeftToSplitting) {
  const std::vector<double> pts = grid(3);
  CdtMesh mesh(pts);
  // (0,0,0)-(2,1,0): its diametral sphere, and every sphere through both, holds (1,0,0) or
  // (1,1,0) strictly inside.
  const VertexId a = 0, b = 2 + 3 * 1;
  ASSERT_FALSE(mesh.find_edge(a, b));
  EXPECT_FALSE(cospherical_around(mesh, a, b));
  EXPECT_FALSE(cospherical_around(mesh, b, a));
  SegmentFlipStats stats;
  EXPECT_FALSE(flip_in_segment(mesh, a, b, {}, 64, stats));
  expect_valid_and_delaunay(mesh);
}

// The regular octahedron (+-1 on each axis, all six points on one sphere): the Delaunay mesh
// has one axis as the edge the four tets share. The PLC is its surface and an inner square
// through that axis and a second one, cut along the second axis: that diagonal is missing
// only by cospherical points, and one 4-4 flip gives it.
plc::Plc octahedron_with_missing_diagonal() {
  std::vector<double> pts;
  for (int k = 0; k < 3; ++k)
    for (double s : {1.0, -1.0})
      for (int j = 0; j < 3; ++j) pts.push_back(j == k ? s : 0.0);
  CdtMesh mesh(pts);
  int axis = -1;  // the axis (points 2k, 2k+1) that the mesh has as an edge
  for (int k = 0; k < 3; ++k)
    if (mesh.find_edge(2 * k, 2 * k + 1)) axis = k;
  EXPECT_GE(axis, 0);
  const int q = 2 * axis, r = q + 1;
  const int a = 2 * ((axis + 1) % 3), b = a + 1;
  const int x = 2 * ((axis + 2) % 3), y = x + 1;
  std::vector<std::vector<int>> tris;
  for (int u : {q, r})
    for (int v : {a, b})
      for (int w : {x, y}) tris.push_back({u, v, w});
  tris.push_back({a, q, b});
  tris.push_back({a, b, r});
  return test::make_plc(pts, tris);
}

// A square pyramid: the base (on the hull) cut along the diagonal the mesh lacks; the flip
// also swaps the two hull triangles.
plc::Plc pyramid_with_missing_diagonal() {
  const std::vector<double> pts = {1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0, 0.25, 0.125, 1.5};
  CdtMesh mesh(pts);
  const bool has_02 = mesh.find_edge(0, 2);
  const int a = has_02 ? 1 : 0, b = a + 2, q = has_02 ? 0 : 1, r = q + 2;
  std::vector<std::vector<int>> tris = {{a, q, b}, {a, b, r}};
  for (int i = 0; i < 4; ++i) tris.push_back({i, (i + 1) % 4, 4});
  return test::make_plc(pts, tris);
}

std::size_t steiner_without_flips(const plc::Plc& plc) {
  CdtMesh mesh(plc.points);
  Recovery recovery(plc, mesh, -1);
  recovery.set_segment_flips(false);
  recovery.run();
  return mesh.num_points() - mesh.num_input_points();
}

TEST(SegmentFlips, OctahedronDiagonalByFlipsNoSteinerPoint) {
  const plc::Plc plc = octahedron_with_missing_diagonal();
  const test::Recovered r = test::recover_and_check(plc);
  EXPECT_EQ(r.stats.segments_missing, 1u);
  EXPECT_EQ(r.stats.segments_cospherical, 1u);
  EXPECT_EQ(r.stats.subsegments_flipped, 1u);
  EXPECT_EQ(r.stats.segment_edge_removals, 1u);
  EXPECT_EQ(r.steiner, 0u);
  EXPECT_NEAR(r.volume, 4.0 / 3.0, 1e-12);
  EXPECT_GT(steiner_without_flips(plc), 0u);  // the conforming splits needed some
}

TEST(SegmentFlips, PyramidBaseDiagonalOnTheHullByFlips) {
  const plc::Plc plc = pyramid_with_missing_diagonal();
  const test::Recovered r = test::recover_and_check(plc);
  EXPECT_EQ(r.stats.segments_missing, 1u);
  EXPECT_EQ(r.stats.segments_cospherical, 1u);
  EXPECT_EQ(r.stats.subsegments_flipped, 1u);
  EXPECT_EQ(r.steiner, 0u);
  EXPECT_NEAR(r.volume, 2.0 * 1.5 / 3.0, 1e-12);
  EXPECT_GT(steiner_without_flips(plc), 0u);
}

// Schönhardt's prism: its reflex diagonals are no Delaunay edges (not cospherical); they are
// still split.
TEST(SegmentFlips, SchoenhardtDiagonalsAreStillSplit) {
  const test::Recovered r = test::recover_and_check(test::schoenhardt(30));
  EXPECT_GT(r.stats.segments_missing, 0u);
  EXPECT_EQ(r.stats.segments_cospherical, 0u);
  EXPECT_EQ(r.stats.subsegments_flipped, 0u);
  EXPECT_GT(r.stats.steiner_on_segments, 0u);
}

}  // namespace
}  // namespace tetmesh::cdt
