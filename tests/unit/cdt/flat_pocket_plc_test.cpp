// -Y's flat pockets (cdt/fill_polyhedron.h) on a generated PLC: a 2 x 1 x 1 box with one loose
// point 1e-8 above its bottom, near the front edge. -Y's recovery splits the bottom and the
// edges around the point; -Y takes those Steiner points out again, and in the stars of the
// removed points a face to the loose point almost, not exactly, coincides with a bottom fan
// triangle beside it (the ear tet between them has shape ~1e-8), so no corner sees the whole
// part: the ears are peeled off first, and then a corner cone fits without any new point.
// Checked once by disabling ear peeling (remove_boundary_vertex.cpp, not committed): -Y then
// had to put 4 interior points into those parts (and took them out again). The FlatPocket
// tests of keep_boundary_test.cpp use a part captured from anchor.off instead.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

#include "plc_properties.h"
#include "tetmesh/io.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::test {
namespace {

const char* const kPoly =
    "# a 2 x 1 x 1 box and a loose point 1e-8 above its bottom, 0.05 behind its front edge\n"
    "9 3 0 0\n"
    "1 0 0 0\n2 2 0 0\n3 2 1 0\n4 0 1 0\n"
    "5 0 0 1\n6 2 0 1\n7 2 1 1\n8 0 1 1\n"
    "9 0.9 0.05 1e-08\n"
    "6 1\n"
    "1 0 1\n4 1 2 3 4\n1 0 2\n4 5 6 7 8\n1 0 3\n4 1 2 6 5\n"
    "1 0 4\n4 2 3 7 6\n1 0 5\n4 3 4 8 7\n1 0 6\n4 4 1 5 8\n"
    "0\n0\n";

std::string write_poly_file() {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("flat_pocket_" + std::to_string(getpid()) + ".poly")).string();
  std::ofstream(path) << kPoly;
  return path;
}

TEST(FlatPocketPlc, MinusYPeelsTheFlatEarsAndNeedsNoNewPoint) {
  const std::string path = write_poly_file();
  MeshData in;
  io::read_poly(path, in);
  std::filesystem::remove(path);
  ASSERT_EQ(in.num_points(), 9u);
  const Expected e = expected_from_plc(in);

  std::string log;
  const MeshData out = tetrahedralize("pYV", in, [&](std::string_view line) {
    log.append(line);
    log += '\n';
  });
  const std::vector<std::string> problems = check_plc_mesh(in, out, e);
  EXPECT_TRUE(problems.empty()) << problems.front();
  // No Steiner point at all: the loose point is an input point, every part was re-filled from
  // its own corners (after ears), none from a new interior point.
  EXPECT_EQ(out.num_points(), in.num_points());
  // With the conforming recovery, -Y's recovery (inside its far box) split segments and facets
  // here, and taking those points out again met the flat pockets. The CDT recovery
  // (recovery.h) needs no Steiner point here at all, so nothing is taken out any more and the
  // flat pockets are not reached by this fixture.
  unsigned segment_points = 0, facet_points = 0, put_off = 1;
  const std::size_t at = log.find("  -Y: ");
  ASSERT_NE(at, std::string::npos) << log;
  ASSERT_EQ(std::sscanf(log.c_str() + at,
                        "  -Y: %u segment and %u facet Steiner points of the recovery taken out "
                        "again, %u points put off the boundary instead",
                        &segment_points, &facet_points, &put_off),
            3)
      << log.substr(at, 200);
  EXPECT_EQ(segment_points + facet_points, 0u);
  EXPECT_EQ(put_off, 0u) << "the flat pockets needed new points: " << log.substr(at, 200);
}

// The CLI's -pYCC: CGAL's exact verification of the same mesh (validity, volume, conformity,
// no Steiner point on the boundary).
TEST(FlatPocketPlc, MinusYCCVerifies) {
  const std::string path = write_poly_file();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  const std::string cmd = "cd '" + dir + "' && '" + std::string(TETMESH_BINARY_DIR) +
                          "/bin/tetmesh' -pYCC '" + path + "' 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[4096];
  for (std::size_t n; (n = fread(buf, 1, sizeof buf, pipe)) > 0;) out.append(buf, n);
  const int status = pclose(pipe);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  for (const char* part : {"PASS  volume", "PASS  conformity", "PASS  segments",
                           "PASS  boundary_steiner", "steiner_points=0"})
    EXPECT_NE(out.find(part), std::string::npos) << part << "\n" << out;
  EXPECT_EQ(out.find("FAIL"), std::string::npos) << out;
  const std::string stem = path.substr(0, path.size() - 5);  // without ".poly"
  for (const char* ext : {".poly", ".1.node", ".1.ele", ".1.face", ".1.edge"})
    std::filesystem::remove(stem + ext);
}

}  // namespace
}  // namespace tetmesh::test
