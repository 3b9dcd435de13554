// -GG output read back by the library's own .msh reader (read_msh, written independently):
// points bit for bit, tets with their corners in order (also 10-node ones, through both
// programs' node-order tables), region attributes and facet markers exactly (the reader takes
// the values of the "region <a>" / "marker <m>" physical names the writer gives tags to).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "output/edges.h"
#include "tetmesh/io.h"
#include "unit/io/surface_test_util.h"

namespace {

using tetmesh::MeshData;
namespace io = tetmesh::io;

MeshData write_and_read(const MeshData& m, const char* name) {
  const std::string path = surface_test::temp_path(name);
  io::write_gmsh(path, m, io::WriteOptions{});
  MeshData back;
  io::read_msh(path, back);
  return back;
}

// Tet corner lists with their attribute, order-independent (the file groups tets by region).
std::multimap<std::vector<int>, double> tets_of(const MeshData& m) {
  std::multimap<std::vector<int>, double> out;
  const std::size_t k = static_cast<std::size_t>(m.corners_per_tet);
  for (std::size_t t = 0; t < m.num_tets(); ++t)
    out.emplace(std::vector<int>(m.tets.begin() + t * k, m.tets.begin() + (t + 1) * k),
                m.num_tet_attributes ? m.tet_attributes[t * m.num_tet_attributes] : 0);
  return out;
}

TEST(gmsh_round_trip, points_tets_regions_and_markers) {
  MeshData m;
  m.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.1, 0.2, -1e-7, 1.0 / 3, 2e300, -0.0};
  m.tets = {0, 1, 2, 3, 0, 2, 1, 4, 1, 2, 3, 5};
  m.num_tet_attributes = 1;
  m.tet_attributes = {-10, 7, 3};  // physical tags: -10 -> 8 (after 7, "region -10"), 7, 3
  m.trifaces = {0, 1, 3, 1, 2, 3, 0, 2, 4};
  m.triface_markers = {-1, 2, -1};  // -1 -> 3 ("marker -1"), 2 -> 2
  const MeshData back = write_and_read(m, "regions.msh");
  ASSERT_EQ(back.points.size(), m.points.size());
  for (std::size_t i = 0; i < m.points.size(); ++i) EXPECT_EQ(back.points[i], m.points[i]) << i;
  EXPECT_TRUE(std::signbit(back.points[17]));  // -0 stays -0
  EXPECT_EQ(tets_of(back), tets_of(m));
  ASSERT_EQ(back.facets.size(), 3u);
  std::multimap<std::vector<int>, int> faces, want{{{0, 1, 3}, -1}, {{1, 2, 3}, 2}, {{0, 2, 4}, -1}};
  for (std::size_t f = 0; f < back.facets.size(); ++f) {
    ASSERT_EQ(back.facets[f].polygons.size(), 1u);
    faces.emplace(back.facets[f].polygons[0], back.facet_markers.at(f));
  }
  EXPECT_EQ(faces, want);
}

TEST(gmsh_round_trip, second_order_tets_keep_our_node_order) {
  MeshData m;
  m.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1};
  m.corners_per_tet = 10;
  m.tets = {0, 1, 2, 3};
  for (const auto& e : tetmesh::output::kSecondOrderEdges) {
    m.tets.push_back(static_cast<int>(m.num_points()));
    for (int x = 0; x < 3; ++x)
      m.points.push_back(0.5 * (m.points[3 * e[0] + x] + m.points[3 * e[1] + x]));
  }
  const MeshData back = write_and_read(m, "o2.msh");
  EXPECT_EQ(back.corners_per_tet, 10);
  EXPECT_EQ(back.tets, m.tets);
  EXPECT_EQ(back.points, m.points);
  ASSERT_EQ(back.tet_attributes.size(), 1u);
  EXPECT_EQ(back.tet_attributes[0], 1);  // no attributes: physical volume 1
}

}  // namespace
