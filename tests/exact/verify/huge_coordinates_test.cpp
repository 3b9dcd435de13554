// Coordinates near the end of the double range: verify_mesh refuses them with a clear Input
// error naming the point (its rounded measures and interval filters would overflow; in Debug a
// cube of 0..1.5e308 tripped CGAL's is_finite assertion), and checks meshes up to 1e30 exactly.
#include <gtest/gtest.h>

#include <string>

#include "exact/verify/verify_fixtures.h"
#include "tetmesh/error.h"
#include "tetmesh/tetrahedralize.h"

namespace {

using tetmesh::MeshData;

// The cube 0..size as a PLC of six quads.
MeshData cube(double size) {
  MeshData m;
  for (int i = 0; i < 8; ++i)
    m.points.insert(m.points.end(), {size * (i & 1), size * ((i >> 1) & 1), size * (i >> 2)});
  for (auto q : {std::vector<int>{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6},
                 {0, 2, 6, 4}, {1, 3, 7, 5}})
    m.facets.push_back(tetmesh::Facet{{q}, {}});
  return m;
}

TEST(verify_huge_coordinates, a_cube_up_to_1e30_verifies) {
  const MeshData in = cube(1e30);
  const MeshData out = tetmesh::tetrahedralize("pQ", in);
  tetverify::VerifyRequest req;
  req.cdt = true;
  const auto results = tetverify::verify_mesh(out, &in, req);
  EXPECT_TRUE(tetverify::all_passed(results)) << tetverify::to_text(results, 0);
}

TEST(verify_huge_coordinates, past_1e30_is_a_clear_input_error) {
  for (double size : {1.5e308, 1e31}) {
    const MeshData in = cube(size);
    const MeshData out = tetmesh::tetrahedralize("pQ", in);
    tetverify::VerifyRequest req;
    req.cdt = true;
    try {
      tetverify::verify_mesh(out, &in, req);
      ADD_FAILURE() << "verified a mesh reaching " << size;
    } catch (const tetmesh::Error& e) {
      EXPECT_EQ(e.kind(), tetmesh::ErrorKind::Input);
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("coordinates too large to verify: mesh point ", 0), 0u) << what;
    }
    // The input alone is named too (the mesh's points are small here).
    try {
      tetverify::verify_mesh(verify_test::star_mesh(), &in, tetverify::VerifyRequest{});
      ADD_FAILURE() << "verified against an input reaching " << size;
    } catch (const tetmesh::Error& e) {
      EXPECT_NE(std::string(e.what()).find("input point"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
