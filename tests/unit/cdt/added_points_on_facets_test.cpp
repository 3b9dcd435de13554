// -i with -p, for points exactly on a facet: they are left out (insert_extra_points.h), so they
// never become facet Steiner points and need no interpolated attributes; the point inside keeps
// the -i file's own attributes, and the input points theirs.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "tetmesh/tetrahedralize.h"

namespace tetmesh {
namespace {

TEST(AddedPointsOnFacets, AreLeftOutAndTheOthersKeepTheirAttributes) {
  MeshData in;
  for (int i = 0; i < 8; ++i)
    in.points.insert(in.points.end(), {2.0 * (i & 1), 2.0 * ((i >> 1) & 1), 2.0 * (i >> 2)});
  for (auto q : {std::vector<int>{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6},
                 {0, 2, 6, 4}, {1, 3, 7, 5}})
    in.facets.push_back(Facet{{q}, {}});
  in.num_point_attributes = 1;
  for (std::size_t i = 0; i < 8; ++i) in.point_attributes.push_back(10.0 + static_cast<double>(i));
  // On the bottom facet, on the top facet, on an edge, inside, outside.
  const std::vector<std::array<double, 3>> added = {
      {1, 1, 0}, {0.5, 1.5, 2}, {1, 0, 0}, {0.75, 1.25, 1.5}, {3, 3, 3}};
  for (const auto& p : added) in.add_points.insert(in.add_points.end(), p.begin(), p.end());
  in.num_add_point_attributes = 1;
  in.add_point_attributes = {1, 2, 3, 4, 5};

  std::vector<std::string> log;
  const MeshData out = tetrahedralize("piV", in, [&](std::string_view l) { log.emplace_back(l); });
  bool reported = false;
  for (const std::string& line : log)
    if (line.find("Added points (-i):") != std::string::npos) {
      reported = true;
      EXPECT_NE(line.find("1 inserted"), std::string::npos) << line;
      EXPECT_NE(line.find("1 outside the domain"), std::string::npos) << line;
      EXPECT_NE(line.find("3 on a facet"), std::string::npos) << line;
    }
  EXPECT_TRUE(reported);
  ASSERT_EQ(out.num_point_attributes, 1);
  ASSERT_EQ(out.num_points(), 9u);
  for (std::size_t i = 0; i < out.num_points(); ++i) {
    const std::array<double, 3> p = {out.points[3 * i], out.points[3 * i + 1], out.points[3 * i + 2]};
    for (std::size_t k = 0; k < added.size(); ++k)
      if (p == added[k]) {
        EXPECT_EQ(k, 3u) << "added point " << k << " is in the mesh";
        EXPECT_EQ(out.point_attributes[i], in.add_point_attributes[k]);
      }
    for (std::size_t v = 0; v < 8; ++v) {
      if (p[0] == in.points[3 * v] && p[1] == in.points[3 * v + 1] && p[2] == in.points[3 * v + 2]) {
        EXPECT_EQ(out.point_attributes[i], in.point_attributes[v]) << "input point " << v;
      }
    }
  }
}

}  // namespace
}  // namespace tetmesh
