// corpora/regressions/needle-quad-nearly-planar.smesh (found by fuzz_plc): a needle 1 across
// and 7.4e11 long whose quad 0-4-5-1 is planar within the default -T by v/l^3 (about 2e-24)
// although point 5 is about 1 off the plane of 0 4 1, as far as the needle is wide. tetmesh
// cuts the quad into triangles; the fuzz target's oracle summed a fan of the quad instead and
// expected twice the volume. The mesh is right for the cut (what -C verifies): the oracle now
// takes its expectations from plc::with_cut_facets, and this test keeps both facts.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "plc/nearly_planar.h"
#include "plc/plc.h"
#include "plc_properties.h"
#include "tetmesh/io.h"
#include "tetmesh/options.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::test {
namespace {

TEST(Regressions, NeedleQuadNearlyPlanarMeshesAsItsCut) {
  MeshData in;
  io::read_smesh(std::string(TETMESH_SOURCE_DIR) +
                     "/corpora/regressions/needle-quad-nearly-planar.smesh",
                 in);
  const MeshData out = tetrahedralize("pQ", in);
  const plc::Plc plc = plc::build_plc(in, parse_switches("pQ"));
  ASSERT_EQ(plc::cut_facets(plc), std::vector<int>{1});  // the quad, cut by -T
  const MeshData cut = plc::with_cut_facets(in, plc);
  const std::vector<std::string> problems = check_plc_mesh(cut, out, expected_from_plc(cut));
  EXPECT_TRUE(problems.empty()) << problems.front();

  // The situation is still there: a fan of the uncut quad encloses about twice the volume.
  const auto fan = enclosed_volume(in);
  const auto cut_volume = enclosed_volume(cut);
  ASSERT_TRUE(fan.has_value() && cut_volume.has_value());
  EXPECT_GT(std::fabs(static_cast<double>(*fan - *cut_volume)), 0.4 * static_cast<double>(*fan));
}

}  // namespace
}  // namespace tetmesh::test
