// Inputs of corpora/regressions/, each named after what once broke.
#include <gtest/gtest.h>

#include <string>

#include "check/mesh_check.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"
#include "tetmesh/tetrahedralize.h"

namespace {

// The split of segment 1-2 rounds exactly onto a loose facet point; the retries once read freed
// memory. Whatever the outcome, it must be a valid mesh or a clean Infeasible error.
TEST(Regressions, SplitPointRoundsOntoLooseVertex) {
  tetmesh::MeshData in;
  tetmesh::io::read_poly(
      std::string(TETMESH_SOURCE_DIR) + "/corpora/regressions/split-point-rounds-onto-loose-vertex.poly",
      in);
  try {
    const tetmesh::MeshData out = tetmesh::tetrahedralize("pQ", in);
    EXPECT_TRUE(tetmesh::check::check_mesh(out, 1).passed());
  } catch (const tetmesh::Error& e) {
    EXPECT_EQ(e.kind(), tetmesh::ErrorKind::Infeasible) << e.what();
    EXPECT_NE(std::string(e.what()).find("segment 1-2"), std::string::npos) << e.what();
  }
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
