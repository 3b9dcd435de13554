// A hole or region point lying exactly on a facet (inside it, on its edge or at a corner) does
// not say which side it means: -p refuses it, naming the point and the facet. Points just off
// the facet are accepted.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "random_plc_fixtures.h"
#include "tetmesh/error.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::test {
namespace {

// Two unit cubes stacked along z, sharing the internal facet z = 1.
MeshData stacked_cubes() {
  PlcBuilder b;
  int v[12];  // corner (i, j, k) of the 1 x 1 x 2 block is v[i + 2 j + 4 k], k = 0, 1, 2
  for (int i = 0; i < 12; ++i) v[i] = b.point(i & 1, (i >> 1) & 1, i >> 2);
  for (int k = 0; k <= 2; ++k) b.facet({{v[4 * k], v[4 * k + 1], v[4 * k + 3], v[4 * k + 2]}});
  for (int k = 0; k < 2; ++k) {
    const int z0 = 4 * k, z1 = 4 * k + 4;
    b.facet({{v[z0], v[z0 + 1], v[z1 + 1], v[z1]}});
    b.facet({{v[z0 + 2], v[z0 + 3], v[z1 + 3], v[z1 + 2]}});
    b.facet({{v[z0], v[z0 + 2], v[z1 + 2], v[z1]}});
    b.facet({{v[z0 + 1], v[z0 + 3], v[z1 + 3], v[z1 + 1]}});
  }
  return b.mesh();
}

std::string refusal(const MeshData& in, const std::string& switches) {
  try {
    tetrahedralize(switches, in);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input) << e.what();
    return e.what();
  }
  return "";
}

TEST(HoleOnFacet, HolePointsOnAFacetAreRefused) {
  const double on_facet[][3] = {{0.5, 0.5, 1.0},   // inside the internal facet
                                {0.5, 0.0, 1.0},   // on an edge of it
                                {1.0, 1.0, 1.0},   // at a corner
                                {0.5, 0.5, 2.0},   // on the top (outer) facet
                                {0.25, 0.75, 0.0}};
  for (const auto& p : on_facet) {
    MeshData in = stacked_cubes();
    in.holes = {p[0], p[1], p[2]};
    const std::string what = refusal(in, "pQ");
    EXPECT_NE(what.find("hole 0 ("), std::string::npos) << what;
    EXPECT_NE(what.find("lies on facet"), std::string::npos) << what;
  }
}

TEST(HoleOnFacet, RegionPointOnTheInternalFacetIsRefused) {
  MeshData in = stacked_cubes();
  in.regions = {0.5, 0.5, 0.5, 7, -1, 0.5, 0.5, 1.0, 9, -1};
  const std::string what = refusal(in, "pAQ");
  EXPECT_NE(what.find("region 1 (0.5"), std::string::npos) << what;
  EXPECT_NE(what.find("lies on facet"), std::string::npos) << what;
}

TEST(HoleOnFacet, TheFacetIsNamedWithItsPlaceInTheFile) {
  MeshData in = stacked_cubes();
  in.facet_sources.file = "s.poly";
  for (std::size_t f = 0; f < in.facets.size(); ++f)
    in.facet_sources.places.push_back(20 + 2 * static_cast<long long>(f));
  in.holes = {0.5, 0.5, 2.0};  // on the top facet, the third one
  const std::string what = refusal(in, "pQ");
  EXPECT_NE(what.find("lies on facet " + std::to_string(2 + in.first_number) + " (s.poly:24), "),
            std::string::npos)
      << what;
}

TEST(HoleOnFacet, PointsJustOffTheFacetWork) {
  MeshData in = stacked_cubes();
  const double z = std::nextafter(1.0, 2.0);  // one ulp above the internal facet
  in.holes = {0.5, 0.5, z};
  const MeshData out = tetrahedralize("pQ", in);
  // The upper cube is the hole: every remaining tet is below z = 1.
  ASSERT_GT(out.num_tets(), 0u);
  for (std::size_t t = 0; t < out.num_tets(); ++t)
    for (int c = 0; c < 4; ++c) EXPECT_LE(out.points[3 * out.tets[4 * t + c] + 2], 1.0);

  MeshData regions = stacked_cubes();
  regions.regions = {0.5, 0.5, std::nextafter(1.0, 0.0), 7, -1, 0.5, 0.5, z, 9, -1};
  const MeshData r = tetrahedralize("pAQ", regions);
  for (std::size_t t = 0; t < r.num_tets(); ++t) {
    double zc = 0;
    for (int c = 0; c < 4; ++c) zc += r.points[3 * r.tets[4 * t + c] + 2] / 4;
    EXPECT_EQ(r.tet_attributes[t], zc < 1 ? 7 : 9);
  }
}

}  // namespace
}  // namespace tetmesh::test
