// DelaunayBuilder (build_delaunay.h): a reused builder gives every build the tets, in the same
// slots, that a fresh build_delaunay gives, whatever it built before (bigger or smaller sets,
// degenerate ones, a flat set it refused).
#include <gtest/gtest.h>

#include <vector>

#include "delaunay/build_delaunay.h"
#include "tetmesh/error.h"
#include "unit/delaunay/point_sets.h"

namespace tetmesh::delaunay {
namespace {

// Every slot: dead in both or the same corners and neighbours.
void expect_same_slots(const TetMesh& a, const TetMesh& b) {
  ASSERT_EQ(a.num_slots(), b.num_slots());
  for (std::size_t s = 0; s < a.num_slots(); ++s) {
    const TetId t = static_cast<TetId>(s);
    ASSERT_EQ(a.is_dead(t), b.is_dead(t)) << "slot " << s;
    if (a.is_dead(t)) continue;
    for (int k = 0; k < 4; ++k) {
      EXPECT_EQ(a.vertices(t)[k], b.vertices(t)[k]) << "slot " << s;
      EXPECT_EQ(a.neighbor(t, k), b.neighbor(t, k)) << "slot " << s;
    }
  }
}

TEST(DelaunayBuilder, ReusedBuilderMatchesFreshBuilds) {
  std::vector<std::vector<double>> sets = {
      testing::uniform_points(300, 1), testing::uniform_points(12, 2),
      testing::lattice_points(4),      testing::sphere_points(9),
      testing::uniform_points(2000, 3), testing::clustered_points(40, 4),
      testing::duplicate_heavy_points(30, 5), testing::uniform_points(5, 6)};
  DelaunayBuilder builder;
  BuildOptions one_thread;
  one_thread.threads = 1;
  for (std::size_t i = 0; i < sets.size(); ++i) {
    SCOPED_TRACE(i);
    const std::vector<double>& p = sets[i];
    const DelaunayResult fresh = build_delaunay(p.data(), p.size() / 3, one_thread);
    const TetMesh& reused = builder.build(p.data(), p.size() / 3);
    EXPECT_EQ(reused.check(true), "");
    expect_same_slots(fresh.mesh, reused);
  }
}

TEST(DelaunayBuilder, RefusesFlatSetsAndBuildsAfterwards) {
  DelaunayBuilder builder;
  const std::vector<double> flat = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0, 2, 3, 0};
  EXPECT_THROW(builder.build(flat.data(), 5), Error);
  const std::vector<double> three = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  EXPECT_THROW(builder.build(three.data(), 3), Error);
  const std::vector<double> p = testing::uniform_points(50, 7);
  const DelaunayResult fresh = build_delaunay(p.data(), 50);
  expect_same_slots(fresh.mesh, builder.build(p.data(), 50));
}

}  // namespace
}  // namespace tetmesh::delaunay
