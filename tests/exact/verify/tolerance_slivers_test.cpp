// tetcheck --tolerance on a tetgen mesh with slivers between nearly coplanar facets that tetgen
// did not merge: ballA.off -p (a fine sphere). A Steiner point tetgen put on a segment of one
// facet lies within the tolerance of its neighbour's plane (0.93 degrees apart), so the sliver
// between them had all four corners within the bound of the neighbour, and its two upper faces
// (interior faces) counted as on that neighbour, covering more than its area: 2 facets failed
// conformity at 1e-4. Interior faces now keep Steiner corners within the rounding bound
// (plc_facets.cpp), and the mesh passes; a Steiner point moved off the surface still fails.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <sys/wait.h>

#include "exact/verify/verify_fixtures.h"

namespace {

using verify_test::temp_dir;

using Outcome = verify_test::CommandOutcome;
using verify_test::run_command;

Outcome run(const std::string& cmd) { return run_command(cmd); }

std::string tetcheck() { return std::string(TETMESH_BINARY_DIR) + "/bin/tetcheck"; }

TEST(tetcheck_tolerance, slivers_beside_a_facet_do_not_cover_it_twice) {
  REQUIRE_TETGEN();
  const std::string dir = temp_dir();
  std::filesystem::copy_file(
      std::string(TETMESH_SOURCE_DIR) + "/corpora/public/trimesh/models/ballA.off", dir + "/ballA.off");
  const std::string cd = "cd '" + dir + "' && ";
  ASSERT_EQ(run(cd + "tetgen -pQ ballA.off").status, 0);
  const std::string check = cd + tetcheck() + " ballA.1 --plc ballA.off";

  for (const char* t : {"1e-4", "5e-5"}) {
    Outcome r = run(check + " --tolerance " + t);
    EXPECT_EQ(r.status, 0) << t << "\n" << r.out;
    EXPECT_NE(r.out.find("PASS  conformity"), std::string::npos) << t << "\n" << r.out;
    EXPECT_NE(r.out.find("facets_not_covered=0"), std::string::npos) << t << "\n" << r.out;
  }
  // Below that, tetgen's own merges of nearly coplanar facets move the boundary farther than
  // the tolerance allows: not covered, as it should be.
  Outcome small = run(check + " --tolerance 2e-5");
  EXPECT_EQ(small.status, 1) << small.out;
  EXPECT_EQ(small.out.find("facets_not_covered=0"), std::string::npos) << small.out;

  // The input points, to tell the Steiner points apart.
  const std::set<std::array<double, 3>> input = verify_test::off_points(dir + "/ballA.off");
  // Every Steiner point moved 0.05 (about 2e-3 of the diagonal, 20 times the bound at 1e-4)
  // away from the centre of the input's box, i.e. off the sphere: conformity must fail.
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& p : input)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  int moved = 0;
  verify_test::rewrite_node_file(dir + "/ballA.1.node", dir + "/moved.1.node",
                                 [&](long, std::array<double, 3>& p) {
                                   if (input.count(p)) return;
                                   double d[3], n = 0;
                                   for (int k = 0; k < 3; ++k)
                                     d[k] = p[k] - (lo[k] + hi[k]) / 2, n += d[k] * d[k];
                                   for (int k = 0; k < 3; ++k) p[k] += 0.05 * d[k] / std::sqrt(n);
                                   ++moved;
                                 });
  ASSERT_GT(moved, 10);
  std::filesystem::copy_file(dir + "/ballA.1.ele", dir + "/moved.1.ele");
  Outcome bad = run(cd + tetcheck() + " moved.1 --plc ballA.off --tolerance 1e-4");
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_NE(bad.out.find("FAIL  conformity"), std::string::npos) << bad.out;
  std::filesystem::remove_all(dir);
}

}  // namespace
