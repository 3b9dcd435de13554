// -Y's flat pockets (cdt/fill_polyhedron.h) on a generated PLC: a pentagonal prism whose top is
// turned by 30 degrees, each side quad cut along a diagonal (reflex edges, so segments need
// Steiner points), with one loose point 8.6e-9 inside the side triangle 3-9-8. -Y takes the 6
// segment Steiner points of the recovery out again; in one removed point's star a face to the
// loose point almost, not exactly, coincides with a fan triangle on 3-9-8 (the ear tet between
// them has shape ~5e-10), so no corner sees the whole part: ears are peeled off first, then a
// cone fits, and the mesh keeps 1 interior Steiner point. Checked by disabling ear peeling
// (remove_boundary_vertex.cpp, not committed): -Y then needs 2 interior points and the first
// test fails. (A box with a loose point 1e-8 above its bottom met flat pockets under the
// conforming recovery; the CDT recovery needs no Steiner point there.) The FlatPocket tests of
// keep_boundary_test.cpp use a part captured from anchor.off instead.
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
    "# pentagonal prism, top turned by 30 degrees, a loose point 8.6e-9 inside side 3-9-8\n"
    "11 3 0 0\n"
    "1 1.0 0.0 0.0\n"
    "2 0.30901699437494745 0.9510565162951535 0.0\n"
    "3 -0.8090169943749473 0.5877852522924732 0.0\n"
    "4 -0.8090169943749476 -0.587785252292473 0.0\n"
    "5 0.30901699437494723 -0.9510565162951536 0.0\n"
    "6 0.8660254037844387 0.49999999999999994 1.5\n"
    "7 -0.20791169081775912 0.9781476007338057 1.5\n"
    "8 -0.9945218953682733 0.10452846326765373 1.5\n"
    "9 -0.4067366430758001 -0.913545457642601 1.5\n"
    "10 0.7431448254773942 -0.6691306063588581 1.5\n"
    "11 -0.6679846057009903 -0.03591167340405201 0.7073829475031645\n"
    "12 1\n"
    "1 0 1\n5 1 2 3 4 5\n1 0 2\n5 6 7 8 9 10\n"
    "1 0 3\n3 1 2 7\n1 0 4\n3 1 7 6\n1 0 5\n3 2 3 8\n1 0 6\n3 2 8 7\n"
    "1 0 7\n3 3 4 9\n1 0 8\n3 3 9 8\n1 0 9\n3 4 5 10\n1 0 10\n3 4 10 9\n"
    "1 0 11\n3 5 1 6\n1 0 12\n3 5 6 10\n"
    "0\n0\n";

std::string write_poly_file() {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("flat_pocket_" + std::to_string(getpid()) + ".poly")).string();
  std::ofstream(path) << kPoly;
  return path;
}

TEST(FlatPocketPlc, MinusYPeelsTheFlatEarsAndNeedsOneInteriorPoint) {
  const std::string path = write_poly_file();
  MeshData in;
  io::read_poly(path, in);
  std::filesystem::remove(path);
  ASSERT_EQ(in.num_points(), 11u);
  const Expected e = expected_from_plc(in);

  std::string log;
  const MeshData out = tetrahedralize("pYV", in, [&](std::string_view line) {
    log.append(line);
    log += '\n';
  });
  const std::vector<std::string> problems = check_plc_mesh(in, out, e);
  EXPECT_TRUE(problems.empty()) << problems.front();
  // -Y took the recovery's segment points out again; one part of a star needed a new interior
  // point, the flat ones were peeled instead (without ears: 2 interior points).
  unsigned segment_points = 0, facet_points = 0, put_off = 0;
  const std::size_t at = log.find("  -Y: ");
  ASSERT_NE(at, std::string::npos) << log;
  ASSERT_EQ(std::sscanf(log.c_str() + at,
                        "  -Y: %u segment and %u facet Steiner points of the recovery taken out "
                        "again, %u points put off the boundary instead",
                        &segment_points, &facet_points, &put_off),
            3)
      << log.substr(at, 200);
  EXPECT_GT(segment_points, 0u) << log.substr(at, 200);
  EXPECT_EQ(put_off, 1u) << "the flat pockets needed new points: " << log.substr(at, 200);
  EXPECT_EQ(out.num_points(), in.num_points() + 1);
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
