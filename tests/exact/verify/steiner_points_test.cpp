// PLC meshes with Steiner points, which tetgen writes as rounded doubles: on slanted facets and
// segments they are not exactly on their facet. Debian tetgen's -pM meshes pass within the
// stated bound (8 ulp of the largest |coordinate|) and report their largest offset; a Steiner
// point moved 1e-3 off its facet, or an input point moved by one ulp, fails.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "exact/verify/plc_fixtures.h"

namespace {

using namespace verify_test;

// A tetrahedron with four slanted facets, cut in two regions by an internal facet through the
// midpoints of DA, DB, DC (all coordinates exact, so every facet is exactly planar). Facet 1 is
// ABC; the side facets are a quad and a triangle each.
const char* kSlantedTetrahedron =
    "7 3 0 0\n"
    "1 0 0 0\n2 4 1 1\n3 1 4 1\n4 1 1 4\n5 0.5 0.5 2\n6 2.5 1 2.5\n7 1 2.5 2.5\n"
    "5 1\n"
    "1 0 1\n3 1 2 3\n"
    "2 0 2\n4 1 2 6 5\n3 5 6 4\n"
    "2 0 3\n4 2 3 7 6\n3 6 7 4\n"
    "2 0 4\n4 3 1 5 7\n3 7 5 4\n"
    "1 0 5\n3 5 6 7\n"
    "0\n"
    "2\n1 1 1 3 10 0\n2 1.5 1.5 1.2 20 0\n";

// tetgen -pMAa0.05: 224 Steiner points on the slanted facets, segments and in the volume.
PlcCase slanted_case() {
  std::string dir = temp_dir();
  std::ofstream(dir + "/stet.poly") << kSlantedTetrahedron;
  PlcCase c = mesh_plc(dir + "/stet.poly", "-pMAfenna0.05");
  std::filesystem::remove_all(dir);
  return c;
}

tetverify::VerifyRequest steiner_request() {
  tetverify::VerifyRequest req = plc_request();
  req.cdt = false;  // -a refines and flips: not constrained Delaunay
  return req;
}

// Index of the mesh vertex at these coordinates, or -1.
int vertex_at(const tetmesh::MeshData& m, double x, double y, double z) {
  for (std::size_t v = 0; v < m.num_points(); ++v)
    if (m.points[3 * v] == x && m.points[3 * v + 1] == y && m.points[3 * v + 2] == z)
      return static_cast<int>(v);
  return -1;
}

TEST(verify_steiner, tetgen_mesh_of_slanted_facets_passes_within_the_bound) {
  REQUIRE_TETGEN();
  PlcCase c = slanted_case();
  auto r = tetverify::verify_mesh(c.mesh, &c.plc, steiner_request());
  EXPECT_TRUE(tetverify::all_passed(r)) << failed_names(r) << "\n" << tetverify::to_text(r, 1);
  const auto& conf = result(r, "conformity");
  EXPECT_GT(conf.count("steiner_points"), 100);
  EXPECT_GE(conf.count("largest_offset_ulps"), 1);  // some point is really off its facet
  EXPECT_LE(conf.count("largest_offset_ulps"), 8);
  EXPECT_NE(conf.note.find("largest offset from a facet"), std::string::npos) << conf.note;
  EXPECT_EQ(result(r, "regions").count("regions"), 2);
  // Exactly (no tolerance for Steiner points) the same mesh fails: the rounding is real.
  tetverify::VerifyRequest exact = steiner_request();
  exact.steiner_ulps = 0;
  auto strict = tetverify::verify_mesh(c.mesh, &c.plc, exact);
  EXPECT_FALSE(result(strict, "conformity").passed) << tetverify::to_text(strict, 1);
}

TEST(verify_steiner, tetgen_pM_mesh_of_a_corpus_surface_passes) {
  REQUIRE_TETGEN();
  // hole.off: tetgen -pM needs 4 Steiner points on its slanted facets.
  std::string dir = temp_dir();
  std::filesystem::copy_file(
      std::string(TETMESH_SOURCE_DIR) + "/corpora/public/TetGenTests/cgal/hole.off",
      dir + "/in.off");
  ASSERT_EQ(std::system(("cd '" + dir + "' && tetgen -QpMfenn in.off >/dev/null 2>&1").c_str()), 0);
  PlcCase c;
  tetmesh::io::read_off(dir + "/in.off", c.plc);
  c.mesh = read_mesh(dir + "/in.1");
  std::filesystem::remove_all(dir);
  tetverify::VerifyRequest req = plc_request();
  req.regions = false;
  auto r = tetverify::verify_mesh(c.mesh, &c.plc, req);
  EXPECT_TRUE(tetverify::all_passed(r)) << failed_names(r) << "\n" << tetverify::to_text(r, 0);
  EXPECT_GT(result(r, "conformity").count("steiner_points"), 0);
  EXPECT_LE(result(r, "conformity").count("largest_offset_ulps"), 8);
}

TEST(verify_steiner, steiner_point_moved_off_its_facet_fails_naming_the_point) {
  REQUIRE_TETGEN();
  PlcCase c = slanted_case();
  // A Steiner point inside facet ABC (normal (-3, -3, 15), D above it): within an ulp of the
  // plane and away from its edges. Moved 1e-3 down, out of the domain.
  const double n[3] = {-3, -3, 15}, len = std::sqrt(9 + 9 + 225.0);
  int moved = -1;
  for (std::size_t v = 7; v < c.mesh.num_points() && moved < 0; ++v) {
    const double* p = &c.mesh.points[3 * v];
    double height = (n[0] * p[0] + n[1] * p[1] + n[2] * p[2]) / len;
    // Barycentric-ish: away from the edges AB, BC, CA (their lines' side tests, scaled).
    double ab = p[0] - 4 * p[1], ca = 4 * p[0] - p[1], bc = 5 - p[0] - p[1];
    if (std::fabs(height) < 1e-12 && ab < -0.3 && ca > 0.3 && bc > 0.3) moved = static_cast<int>(v);
  }
  ASSERT_GE(moved, 0);
  for (int k = 0; k < 3; ++k) c.mesh.points[3 * moved + k] -= 1e-3 * n[k] / len;
  auto r = tetverify::verify_mesh(c.mesh, &c.plc, steiner_request());
  const auto& conf = result(r, "conformity");
  EXPECT_FALSE(conf.passed);
  EXPECT_TRUE(names(conf, "point", moved)) << tetverify::to_text(conf, 1);
  EXPECT_TRUE(names(conf, "facet", 0)) << tetverify::to_text(conf, 1);  // ABC no longer covered
  EXPECT_GE(conf.count("steiner_points_off_facets"), 1);
  EXPECT_TRUE(result(r, "orientation").passed);  // only conformity is broken
}

TEST(verify_steiner, input_point_moved_by_one_ulp_fails) {
  REQUIRE_TETGEN();
  PlcCase c = slanted_case();
  int b = vertex_at(c.mesh, 4, 1, 1);
  ASSERT_GE(b, 0);
  c.mesh.points[3 * b] = std::nextafter(4.0, 5.0);  // well within the Steiner bound
  auto r = tetverify::verify_mesh(c.mesh, &c.plc, steiner_request());
  const auto& conf = result(r, "conformity");
  EXPECT_FALSE(conf.passed);
  EXPECT_TRUE(names(conf, "input point", 1)) << tetverify::to_text(conf, 1);
  EXPECT_EQ(conf.count("input_points_not_exact"), 1);
  EXPECT_FALSE(result(r, "segments").passed);
}

}  // namespace
