// tetcheck --tolerance T accepts a facet planar within T by the v / l^3 rule of tetmesh -T
// (manual 3.2.7), not only by distance: a mesh made with -pT passes tetcheck with the same T.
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

std::string bin(const char* program) {
  return std::string(TETMESH_BINARY_DIR) + "/bin/" + program;
}

// A unit cube whose corner (1, 1, 1) is raised by 6e-6 (the side facets stay planar): the top
// facet is planar within -T1e-6 by v / l^3 (about 6.8e-7) but that corner is 6e-6 = 3.5 x
// (1e-6 x the box diagonal) off the plane of the other three, so the distance rule alone
// refuses it. tetmesh -pT1e-6 cuts it into two triangles, with a sliver tet under them.
void write_bent_cube(const std::string& path) {
  std::ofstream out(path);
  out << "8 3 0 0\n"
      << "1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n"
      << "5 0 0 1\n6 1 0 1\n7 1 1 1.000006\n8 0 1 1\n"
      << "6 0\n"
      << "1\n4 1 2 3 4\n1\n4 5 6 7 8\n1\n4 1 2 6 5\n"
      << "1\n4 2 3 7 6\n1\n4 3 4 8 7\n1\n4 4 1 5 8\n"
      << "0\n0\n";
}

TEST(tetcheck_tolerance, accepts_facets_planar_by_the_same_rule_as_tetmesh_T) {
  const std::string dir = temp_dir();
  write_bent_cube(dir + "/box.poly");
  const std::string cd = "cd '" + dir + "' && ";
  // Exactly planar facets only: tetmesh refuses the box without -T.
  EXPECT_EQ(run(cd + bin("tetmesh") + " -pQ box.poly").status, 3);
  Outcome mesh = run(cd + bin("tetmesh") + " -pT1e-6Q box.poly");
  ASSERT_EQ(mesh.status, 0) << mesh.out;
  const std::string check = cd + bin("tetcheck") + " box.1 --plc box.poly";

  Outcome tolerant = run(check + " --tolerance 1e-6");
  EXPECT_EQ(tolerant.status, 0) << tolerant.out;
  for (const char* part : {"PASS  conformity", "PASS  volume", "PASS  segments",
                           "facets_not_planar=0", "facets_planar_by_flatness=1",
                           "boundary moved at most 6e-06",
                           "1 of them farther off than the bound, with v/l^3 <= 1e-06"})
    EXPECT_NE(tolerant.out.find(part), std::string::npos) << part << "\n" << tolerant.out;

  // Below the facet's v / l^3 it is not planar: refused, as tetmesh -T1e-7 refuses it.
  EXPECT_EQ(run(cd + bin("tetmesh") + " -pT1e-7Q box.poly").status, 3);
  Outcome strict = run(check + " --tolerance 1e-7");
  EXPECT_EQ(strict.status, 1) << strict.out;
  EXPECT_NE(strict.out.find("facets_not_planar=1"), std::string::npos) << strict.out;
  // Without a tolerance it is not planar either.
  EXPECT_EQ(run(check).status, 1);
  std::filesystem::remove_all(dir);
}

TEST(tetcheck_tolerance, mpi_off_meshed_with_T1e_6_passes_with_tolerance_1e_6) {
  // The corpus surface whose 7 facets tetcheck used to call "not planar within the tolerance"
  // (distance 1e-6 x diagonal) although tetmesh -T1e-6 accepts them by v / l^3.
  const std::string dir = temp_dir();
  std::filesystem::copy_file(
      std::string(TETMESH_SOURCE_DIR) + "/corpora/public/TetGenTests/cgal/mpi.off",
      dir + "/mpi.off");
  const std::string cd = "cd '" + dir + "' && ";
  ASSERT_EQ(run(cd + bin("tetmesh") + " -pT1e-6Q mpi.off").status, 0);
  Outcome r = run(cd + bin("tetcheck") + " mpi.1 --plc mpi.off --tolerance 1e-6");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("facets_not_planar=0"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("FAIL"), std::string::npos) << r.out;

  // The bent facets' bound is their points' distance, not anything: a point inside the
  // x = -10 side moved outwards by 1e-3 (30 times more than any input point there is off)
  // fails conformity. A Steiner point when there is one; since the CDT recovery there is none
  // on that side, and an input point moved fails as well.
  const std::set<std::array<double, 3>> input = verify_test::off_points(dir + "/mpi.off");
  ASSERT_EQ(input.size(), 90u);
  // The last input point inside that side (the fallback when no Steiner point is there).
  long last_side_input = -1;
  bool steiner_there = false;
  {
    std::ifstream nodes(dir + "/mpi.1.node");
    std::string header;
    std::getline(nodes, header);
    std::string row;
    while (std::getline(nodes, row)) {
      std::istringstream fields(row);
      long id;
      std::array<double, 3> p;
      if (!(fields >> id >> p[0] >> p[1] >> p[2])) continue;
      if (!(std::abs(p[0] + 10) < 0.05 && std::abs(p[1]) < 9 && std::abs(p[2]) < 9)) continue;
      if (!input.count(p)) steiner_there = true;
      else last_side_input = id;
    }
  }
  if (steiner_there) last_side_input = -1;
  bool moved = false;
  verify_test::rewrite_node_file(dir + "/mpi.1.node", dir + "/moved.1.node",
                                 [&](long id, std::array<double, 3>& p) {
                                   if (!moved && std::abs(p[0] + 10) < 0.05 && std::abs(p[1]) < 9 &&
                                       std::abs(p[2]) < 9 && (!input.count(p) || id == last_side_input))
                                     p[0] -= 1e-3, moved = true;
                                 });
  ASSERT_TRUE(moved);
  std::filesystem::copy_file(dir + "/mpi.1.ele", dir + "/moved.1.ele");
  Outcome bad = run(cd + bin("tetcheck") + " moved.1 --plc mpi.off --tolerance 1e-6");
  EXPECT_EQ(bad.status, 1) << bad.out;
  EXPECT_NE(bad.out.find("FAIL  conformity"), std::string::npos) << bad.out;
  std::filesystem::remove_all(dir);
}

}  // namespace
