// Meshes that tetmesh -p legitimately outputs and the exact checks must accept: exactly coplanar
// facets merged across their shared edge (faces crossing it), surfaces that touch along an edge
// (4 facets there), and Steiner slivers lying flat on a facet. Each mutation or variant that
// must still fail is tested beside it.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "exact/verify/verify_fixtures.h"

namespace {

using namespace verify_test;

// Cube corner v = x + 2y + 4z of the unit cube moved by (dx, dy, 0).
void add_cube_points(std::vector<double>& xyz, double dx, double dy) {
  for (int v = 0; v < 8; ++v) {
    xyz.push_back((v & 1) + dx);
    xyz.push_back(((v >> 1) & 1) + dy);
    xyz.push_back((v >> 2) & 1);
  }
}

// The 6 tets around the diagonal 0-7, positive. Every cube face is split by the diagonal
// through corner 0 or 7: 0-3, 0-5, 0-6, 4-7, 2-7, 1-7.
void add_cube_tets(tetmesh::MeshData& m, const int (&corner)[8]) {
  const int paths[6][4] = {{0, 1, 3, 7}, {0, 1, 5, 7}, {0, 2, 3, 7},
                           {0, 2, 6, 7}, {0, 4, 5, 7}, {0, 4, 6, 7}};
  for (const auto& p : paths) {
    int t[4] = {corner[p[0]], corner[p[1]], corner[p[2]], corner[p[3]]};
    const double* a = &m.points[3 * t[0]];
    double u[3][3];
    for (int k = 0; k < 3; ++k)
      for (int i = 0; i < 3; ++i) u[k][i] = m.points[3 * t[k + 1] + i] - a[i];
    double det = u[0][0] * (u[1][1] * u[2][2] - u[1][2] * u[2][1]) -
                 u[0][1] * (u[1][0] * u[2][2] - u[1][2] * u[2][0]) +
                 u[0][2] * (u[1][0] * u[2][1] - u[1][1] * u[2][0]);
    if (det < 0) std::swap(t[2], t[3]);
    m.tets.insert(m.tets.end(), t, t + 4);
  }
}

// The cube's surface as 12 triangles whose diagonals are the other ones (1-2, 1-4, 2-4, 5-6,
// 3-6, 3-5): no mesh edge of add_cube_tets lies on them.
void add_cube_facets(tetmesh::MeshData& plc, const int (&corner)[8]) {
  const int tris[12][3] = {{0, 1, 2}, {1, 3, 2}, {0, 1, 4}, {1, 5, 4}, {0, 2, 4}, {2, 6, 4},
                           {4, 5, 6}, {5, 7, 6}, {2, 3, 6}, {3, 7, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& t : tris) {
    tetmesh::Facet f;
    f.polygons.push_back({corner[t[0]], corner[t[1]], corner[t[2]]});
    plc.facets.push_back(f);
  }
}

constexpr int kIdentity[8] = {0, 1, 2, 3, 4, 5, 6, 7};

struct Case {
  tetmesh::MeshData plc, mesh;
};

Case crossed_cube() {
  Case c;
  add_cube_points(c.plc.points, 0, 0);
  add_cube_facets(c.plc, kIdentity);
  c.mesh.points = c.plc.points;
  add_cube_tets(c.mesh, kIdentity);
  return c;
}

tetverify::VerifyRequest request(bool merge) {
  tetverify::VerifyRequest req;
  req.cdt = true;
  req.merge_coplanar = merge;
  req.max_offenders = 100;
  return req;
}

TEST(verify_coplanar, faces_crossing_merged_diagonals_pass) {
  Case c = crossed_cube();
  auto r = tetverify::verify_mesh(c.mesh, &c.plc, request(true));
  EXPECT_TRUE(tetverify::all_passed(r)) << failed_names(r) << "\n" << tetverify::to_text(r, 0);
  EXPECT_EQ(result(r, "conformity").count("coplanar_groups"), 6);
  EXPECT_EQ(result(r, "conformity").count("facets_in_coplanar_groups"), 12);
  // The 6 diagonals, once per facet.
  EXPECT_EQ(result(r, "segments").count("edges_inside_coplanar_groups"), 12);
}

TEST(verify_coplanar, without_merging_the_diagonals_are_required) {
  // The -M view of the same mesh: every triangle on its own, so its diagonal is a segment.
  Case c = crossed_cube();
  auto r = tetverify::verify_mesh(c.mesh, &c.plc, request(false));
  const auto& seg = result(r, "segments");
  EXPECT_FALSE(seg.passed);
  EXPECT_EQ(seg.count("segments_not_covered"), 12);  // 6 diagonals, once per facet
  EXPECT_FALSE(result(r, "conformity").passed);
  EXPECT_EQ(result(r, "conformity").count("coplanar_groups"), 0);
}

TEST(verify_coplanar, face_moved_off_the_merged_surface_fails) {
  // A tet glued under face (0, 1, 3) of the bottom: its apex is below z = 0, so three boundary
  // faces leave the surface and the volume grows (the bottom stays covered: (0, 1, 3) is an
  // interior face on it now).
  Case c = crossed_cube();
  const int apex = static_cast<int>(c.mesh.num_points());
  c.mesh.points.insert(c.mesh.points.end(), {0.75, 0.25, -0.125});
  c.mesh.tets.insert(c.mesh.tets.end(), {0, 3, 1, apex});
  auto r = tetverify::verify_mesh(c.mesh, &c.plc, request(true));
  ASSERT_TRUE(result(r, "orientation").passed) << tetverify::to_text(r, 0);
  const auto& conf = result(r, "conformity");
  EXPECT_FALSE(conf.passed);
  EXPECT_EQ(conf.count("boundary_faces_off_facets"), 3);
  EXPECT_TRUE(names(conf, "face", -1)) << tetverify::to_text(conf, 0);
  EXPECT_FALSE(result(r, "volume").passed);
}

TEST(verify_coplanar, coplanar_facets_with_different_markers_keep_their_edge) {
  Case c = crossed_cube();
  c.plc.facet_markers.assign(12, 1);
  c.plc.facet_markers[1] = 2;  // the bottom's second triangle (1, 3, 2)
  auto r = tetverify::verify_mesh(c.mesh, &c.plc, request(true));
  EXPECT_EQ(result(r, "conformity").count("coplanar_groups"), 5);
  const auto& seg = result(r, "segments");
  EXPECT_FALSE(seg.passed);
  EXPECT_EQ(seg.count("segments_not_covered"), 2);  // edge 1-2, once per facet
  bool named = false;
  for (const auto& o : seg.offenders)
    named = named || (o.vertices.size() == 2 && std::min(o.vertices[0], o.vertices[1]) == 1 &&
                      std::max(o.vertices[0], o.vertices[1]) == 2);
  EXPECT_TRUE(named) << tetverify::to_text(seg, 0);
  EXPECT_FALSE(result(r, "conformity").passed);
}

// Two cubes touching along the edge x = y = 1: that edge is in 4 facets and 4 boundary faces.
Case cubes_sharing_an_edge() {
  Case c;
  add_cube_points(c.plc.points, 0, 0);
  add_cube_points(c.plc.points, 1, 1);
  add_cube_facets(c.plc, kIdentity);
  const int second[8] = {8, 9, 10, 11, 12, 13, 14, 15};
  add_cube_facets(c.plc, second);
  // The mesh has the shared corners once: B's corners 0 and 4 are A's 3 and 7.
  c.mesh.points = c.plc.points;
  add_cube_tets(c.mesh, kIdentity);
  const int merged[8] = {3, 9, 10, 11, 7, 13, 14, 15};
  add_cube_tets(c.mesh, merged);
  return c;
}

TEST(verify_coplanar, cubes_sharing_an_edge_pass_closed_boundary) {
  Case c = cubes_sharing_an_edge();
  auto r = tetverify::verify_mesh(c.mesh, &c.plc, request(true));
  EXPECT_TRUE(tetverify::all_passed(r)) << failed_names(r) << "\n" << tetverify::to_text(r, 0);
  const auto& closed = result(r, "closed_boundary");
  EXPECT_EQ(closed.count("edges_where_the_plc_is_not_manifold"), 1);
  EXPECT_EQ(closed.count("repeated_edges"), 0);
  EXPECT_EQ(closed.count("non_manifold_vertices"), 0);
}

TEST(verify_coplanar, pinched_boundary_without_such_a_plc_fails) {
  // Without the PLC (a point set) nothing explains the 4 faces at the edge.
  Case c = cubes_sharing_an_edge();
  auto r = tetverify::verify_mesh(c.mesh, nullptr, request(true));
  const auto& closed = result(r, "closed_boundary");
  EXPECT_FALSE(closed.passed);
  EXPECT_EQ(closed.count("repeated_edges"), 2);
  // With the facets of one cube only the edge has 2 facets: 4 faces there are not explained.
  Case one = cubes_sharing_an_edge();
  one.plc.facets.resize(12);
  auto s = tetverify::verify_mesh(one.mesh, &one.plc, request(true));
  EXPECT_FALSE(result(s, "closed_boundary").passed);
}

// tetmesh itself, run at test time on a copy in a temporary directory.
std::string tetmesh_binary() { return std::string(TETMESH_BINARY_DIR) + "/bin/tetmesh"; }

#define REQUIRE_TETMESH()                                                  \
  do {                                                                     \
    if (!std::filesystem::exists(tetmesh_binary()))                        \
      GTEST_SKIP() << "tetmesh not built in " << TETMESH_BINARY_DIR;       \
  } while (0)

tetmesh::MeshData run_tetmesh(const std::string& dir, const std::string& name,
                              const std::string& switches) {
  std::string cmd = "cd '" + dir + "' && '" + tetmesh_binary() + "' -Q" + switches + " " + name +
                    " >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("tetmesh failed in " + dir);
  return read_mesh(dir + "/" + std::filesystem::path(name).stem().string() + ".1");
}

TEST(verify_coplanar, tetmesh_mesh_of_a_triangulated_cube_passes) {
  REQUIRE_TETMESH();
  Case c = crossed_cube();
  std::string dir = temp_dir();
  {
    std::ofstream off(dir + "/cube.off");
    off << "OFF\n8 12 0\n";
    for (int v = 0; v < 8; ++v)
      off << c.plc.points[3 * v] << " " << c.plc.points[3 * v + 1] << " "
          << c.plc.points[3 * v + 2] << "\n";
    for (const auto& f : c.plc.facets)
      off << "3 " << f.polygons[0][0] << " " << f.polygons[0][1] << " " << f.polygons[0][2]
          << "\n";
  }
  tetmesh::MeshData plc, mesh = run_tetmesh(dir, "cube.off", "pn");
  tetmesh::io::read_off(dir + "/cube.off", plc);
  std::filesystem::remove_all(dir);
  auto r = tetverify::verify_mesh(mesh, &plc, request(true));
  EXPECT_TRUE(tetverify::all_passed(r)) << failed_names(r) << "\n" << tetverify::to_text(r, 0);
  EXPECT_EQ(result(r, "conformity").count("coplanar_groups"), 6);
}

TEST(verify_coplanar, steiner_slivers_flat_on_a_facet_are_counted_once) {
  REQUIRE_TETMESH();
  // part.off -pM: rounded Steiner points make slivers with all 4 corners within the bound of
  // a facet (e.g. facet 107); their faces lie over the facet twice and were counted twice.
  std::string dir = temp_dir();
  std::filesystem::copy_file(
      std::string(TETMESH_SOURCE_DIR) + "/corpora/public/TetGenTests/cgal/part.off",
      dir + "/part.off");
  tetmesh::MeshData plc, mesh = run_tetmesh(dir, "part.off", "pMn");
  tetmesh::io::read_off(dir + "/part.off", plc);
  std::filesystem::remove_all(dir);
  tetverify::VerifyRequest req = request(false);
  req.cdt = false;
  auto r = tetverify::verify_mesh(mesh, &plc, req);
  EXPECT_TRUE(tetverify::all_passed(r)) << failed_names(r) << "\n" << tetverify::to_text(r, 0);
  EXPECT_GT(result(r, "conformity").count("faces_over_flat_tets"), 0);
}

TEST(verify_coplanar, steiner_slivers_flat_on_a_facet_are_no_region_of_their_own) {
  REQUIRE_TETMESH();
  // anchor.off -pAA (tools/switch_sweep): one region, attribute 1 everywhere (as tetgen -pAA);
  // 27 slivers flat on boundary facets had both big faces on a facet and were counted as
  // regions sharing attribute 1, failing -AA's distinct attributes.
  std::string dir = temp_dir();
  std::filesystem::copy_file(
      std::string(TETMESH_SOURCE_DIR) + "/corpora/public/TetGenTests/cgal/anchor.off",
      dir + "/anchor.off");
  tetmesh::MeshData plc, mesh = run_tetmesh(dir, "anchor.off", "pAAn");
  tetmesh::io::read_off(dir + "/anchor.off", plc);
  std::filesystem::remove_all(dir);
  tetverify::VerifyRequest req = request(true);
  req.regions = true;
  req.region_attribute_mode = 2;
  auto r = tetverify::verify_mesh(mesh, &plc, req);
  EXPECT_TRUE(tetverify::all_passed(r)) << failed_names(r) << "\n" << tetverify::to_text(r, 0);
  EXPECT_GT(result(r, "conformity").count("faces_over_flat_tets"), 0);
  EXPECT_EQ(result(r, "regions").count("regions"), 1);
}

}  // namespace
