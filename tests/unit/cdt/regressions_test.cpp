// Inputs of corpora/regressions/, each named after what once broke.
#include <gtest/gtest.h>

#include <string>

#include "check/mesh_check.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"
#include "tetmesh/tetrahedralize.h"

namespace {

// Loose point 5 lies half an ulp outside segment 1-2, where the segment's midpoint rounds to.
// The split once read freed memory on its retry, then ended in "cannot split segment 1-2":
// the retries along the segment built a chain of rounded split points on a line through
// point 5, so one subsegment held it exactly. The split now goes beside the point (its
// reflection across the segment): one Steiner point, a valid mesh conforming to the PLC.
TEST(Regressions, SplitPointRoundsOntoLooseVertex) {
  tetmesh::MeshData in;
  tetmesh::io::read_poly(
      std::string(TETMESH_SOURCE_DIR) + "/corpora/regressions/split-point-rounds-onto-loose-vertex.poly",
      in);
  const tetmesh::MeshData out = tetmesh::tetrahedralize("pQCC", in);
  EXPECT_TRUE(tetmesh::check::check_mesh(out, 1).passed());
  ASSERT_EQ(out.num_points(), 5u);  // the four corners and the split point (point 5 is outside)
  const double* split = &out.points[3 * 4];
  EXPECT_EQ(split[0], 0.5);
  EXPECT_EQ(split[1], 1.0000000000000002);  // one ulp above 1: below point 5, across the segment
  EXPECT_EQ(split[2], 0.0);
  EXPECT_EQ(out.num_tets(), 2u);
}

// -J keeps every input point, duplicates included, in input order (TetGen -pJ), with the
// duplicate's own marker; without -J the duplicate is dropped.
TEST(Regressions, JettisonOffKeepsDuplicatePoints) {
  tetmesh::MeshData in;
  for (int i = 0; i < 8; ++i) in.points.insert(in.points.end(), {double(i & 1), double(i >> 1 & 1), double(i >> 2 & 1)});
  in.points.insert(in.points.end(), {0, 0, 0});  // point 8 repeats point 0
  in.point_markers = {0, 0, 0, 0, 0, 0, 0, 0, 7};
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) in.facets.push_back(tetmesh::Facet{{{q[0], q[1], q[2], q[3]}}, {}});
  const tetmesh::MeshData kept = tetmesh::tetrahedralize("pQJ", in);
  ASSERT_EQ(kept.num_points(), 9u);
  EXPECT_EQ(kept.points[24], 0.0);
  EXPECT_EQ(kept.point_markers[8], 7);
  for (int v : kept.tets) EXPECT_NE(v, 8);  // tets use the first copy
  EXPECT_TRUE(tetmesh::check::check_mesh(kept, 1).passed());
  const tetmesh::MeshData dropped = tetmesh::tetrahedralize("pQ", in);
  EXPECT_EQ(dropped.num_points(), 8u);
}

}  // namespace
