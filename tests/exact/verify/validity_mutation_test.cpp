// Validity checks: valid meshes pass; each mutation makes the right check fail and name the
// item it broke.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "exact/verify/verify_fixtures.h"
#include "tetmesh/error.h"

namespace {

using tetmesh::MeshData;
using tetverify::verify_mesh;
using namespace verify_test;

TEST(verify_validity, valid_meshes_pass_every_check) {
  for (const MeshData& m : {star_mesh(), bipyramid_mesh()}) {
    auto results = verify_mesh(m, nullptr, everything());
    EXPECT_TRUE(tetverify::all_passed(results)) << tetverify::to_text(results, 0);
    EXPECT_TRUE(result(results, "neighbors").applicable);
    EXPECT_TRUE(result(results, "cgal_identity").applicable);
  }
}

TEST(verify_validity, tetgen_mesh_passes_every_check) {
  REQUIRE_TETGEN();
  const MeshData& m = tetgen_mesh();
  ASSERT_GT(m.num_tets(), 200u);
  auto results = verify_mesh(m, nullptr, everything());
  EXPECT_TRUE(tetverify::all_passed(results)) << tetverify::to_text(results, 1);
  for (const char* name : {"neighbors", "trifaces", "volume", "cgal_identity"})
    EXPECT_TRUE(result(results, name).applicable) << name;
  EXPECT_EQ(result(results, "orientation").count("negative"), 0);
}

TEST(verify_validity, swapped_corners_make_the_tet_negative) {
  MeshData m = star_mesh();
  std::swap(m.tets[4 * 2 + 0], m.tets[4 * 2 + 1]);
  auto results = verify_mesh(m, nullptr, everything());
  const auto& r = result(results, "orientation");
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.failures, 1u);
  EXPECT_TRUE(names(r, "tet", 2));
  EXPECT_EQ(r.count("negative"), 1);
  // Its faces now run the same way as its neighbours' faces.
  EXPECT_FALSE(result(results, "face_sharing").passed);
  EXPECT_TRUE(result(results, "indices").passed);
}

TEST(verify_validity, swapped_corners_in_a_tetgen_mesh) {
  REQUIRE_TETGEN();
  MeshData m = tetgen_mesh();
  const std::size_t t = m.num_tets() / 2;
  std::swap(m.tets[4 * t + 1], m.tets[4 * t + 3]);
  auto results = verify_mesh(m, nullptr, everything());
  const auto& r = result(results, "orientation");
  EXPECT_FALSE(r.passed);
  ASSERT_EQ(r.offenders.size(), 1u);
  EXPECT_EQ(r.offenders[0].id, static_cast<long long>(t));
  EXPECT_EQ(r.offenders[0].coordinates.size(), 12u);
}

TEST(verify_validity, flat_tet_is_named) {
  MeshData m = star_mesh();
  // Move the interior point onto the face (1, 2, 3): the tet that replaced corner 0 flattens.
  m.points[12] = 0.25, m.points[13] = 0.25, m.points[14] = 0.5;  // exactly on x + y + z = 1
  auto results = verify_mesh(m, nullptr, everything());
  const auto& r = result(results, "orientation");
  EXPECT_FALSE(r.passed);
  EXPECT_EQ(r.count("flat"), 1);
  EXPECT_TRUE(names(r, "tet", 0));
  EXPECT_FALSE(names(r, "tet", 1));
}

TEST(verify_validity, out_of_range_index_is_named_and_nothing_else_runs) {
  for (int bad : {5, -1}) {
    MeshData m = star_mesh();
    m.tets[4 * 3 + 2] = bad;
    auto results = verify_mesh(m, nullptr, everything());
    const auto& r = result(results, "indices");
    EXPECT_FALSE(r.passed);
    EXPECT_TRUE(names(r, "tet", 3));
    EXPECT_EQ(r.count("out_of_range"), 1);
    EXPECT_FALSE(result(results, "orientation").applicable);
    EXPECT_FALSE(result(results, "volume").applicable);
    EXPECT_FALSE(tetverify::all_passed(results));
  }
}

TEST(verify_validity, repeated_corner_is_named) {
  MeshData m = star_mesh();
  m.tets[4 * 1 + 3] = m.tets[4 * 1 + 0];
  auto results = verify_mesh(m, nullptr, everything());
  EXPECT_TRUE(names(result(results, "indices"), "tet", 1));
  EXPECT_EQ(result(results, "indices").count("repeated_corner"), 1);
}

TEST(verify_validity, duplicated_tet_crowds_its_faces_and_adds_volume) {
  REQUIRE_TETGEN();
  MeshData m = tetgen_mesh();
  const std::size_t t = 17, copy = m.num_tets();
  m.tets.insert(m.tets.end(), m.tets.begin() + 4 * t, m.tets.begin() + 4 * t + 4);
  m.neighbors.clear();
  auto results = verify_mesh(m, nullptr, everything());
  const auto& r = result(results, "face_sharing");
  EXPECT_FALSE(r.passed);
  ASSERT_FALSE(r.offenders.empty());
  const std::string tag = "tet " + std::to_string(t + 1);  // messages use the file numbering
  const std::string copy_tag = "tet " + std::to_string(copy + 1);
  for (const auto& o : r.offenders) {
    EXPECT_NE(o.what.find(tag), std::string::npos) << o.what;
    EXPECT_NE(o.what.find(copy_tag), std::string::npos) << o.what;
  }
  EXPECT_EQ(r.failures, 4u);  // each of its 4 faces
  EXPECT_FALSE(result(results, "volume").passed);
  EXPECT_NE(result(results, "volume").offenders.at(0).what.find("larger"), std::string::npos);
  EXPECT_TRUE(names(result(results, "cgal_identity"), "tet", static_cast<long long>(copy)));
}

TEST(verify_validity, dropped_interior_tet_leaves_a_volume_gap) {
  REQUIRE_TETGEN();
  MeshData m = tetgen_mesh();
  // The first tet with no boundary face.
  std::size_t t = 0;
  while (std::count(m.neighbors.begin() + 4 * t, m.neighbors.begin() + 4 * t + 4, -1) > 0) ++t;
  m.tets.erase(m.tets.begin() + 4 * t, m.tets.begin() + 4 * t + 4);
  m.neighbors.clear();
  auto results = verify_mesh(m, nullptr, everything());
  const auto& v = result(results, "volume");
  EXPECT_FALSE(v.passed);
  EXPECT_NE(v.offenders.at(0).what.find("smaller"), std::string::npos);
  EXPECT_TRUE(result(results, "face_sharing").passed);
  EXPECT_TRUE(result(results, "closed_boundary").passed);  // the cavity is a closed surface
  const auto& hull = result(results, "convex_hull");
  EXPECT_FALSE(hull.passed);
  EXPECT_EQ(hull.failures, 4u);  // the 4 faces around the cavity
}

TEST(verify_validity, dropped_hull_tet_opens_the_boundary_to_the_hull_check) {
  MeshData m = star_mesh();
  m.tets.erase(m.tets.begin(), m.tets.begin() + 4);  // tet 0 held the hull face (1, 2, 3)
  m.neighbors.clear();
  auto results = verify_mesh(m, nullptr, everything());
  EXPECT_FALSE(result(results, "volume").passed);
  const auto& hull = result(results, "convex_hull");
  EXPECT_FALSE(hull.passed);
  bool names_missing_hull_face = false;
  for (const auto& o : hull.offenders) names_missing_hull_face |= o.kind == "hull face";
  EXPECT_TRUE(names_missing_hull_face);
}

TEST(verify_validity, wrong_neighbour_is_named) {
  REQUIRE_TETGEN();
  MeshData m = tetgen_mesh();
  const std::size_t t = 5;
  int k = m.neighbors[4 * t] >= 0 ? 0 : 1;
  m.neighbors[4 * t + k] = m.neighbors[4 * t + k] == 0 ? 1 : 0;
  auto results = verify_mesh(m, nullptr, everything());
  const auto& r = result(results, "neighbors");
  EXPECT_FALSE(r.passed);
  ASSERT_EQ(r.failures, 1u);
  EXPECT_EQ(r.offenders[0].id, static_cast<long long>(t));
  EXPECT_NE(r.offenders[0].what.find("opposite corner " + std::to_string(k)), std::string::npos);
  EXPECT_TRUE(result(results, "orientation").passed);
}

TEST(verify_validity, missing_boundary_neighbour_marker_is_named) {
  MeshData m = bipyramid_mesh();
  m.neighbors[0] = 1;  // tet 0 has no neighbour opposite corner 0
  auto results = verify_mesh(m, nullptr, everything());
  EXPECT_TRUE(names(result(results, "neighbors"), "tet", 0));
}

TEST(verify_validity, removed_boundary_face_from_face_list_is_noticed) {
  REQUIRE_TETGEN();
  MeshData m = tetgen_mesh();
  // Replace a listed face with one that is no face of the mesh.
  std::size_t f = 3;
  m.trifaces[3 * f + 2] = m.trifaces[3 * f + 2] == 0 ? 1 : 0;
  auto results = verify_mesh(m, nullptr, everything());
  const auto& r = result(results, "trifaces");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(names(r, "face", static_cast<long long>(f)) || r.count("boundary_not_listed") > 0);
}

TEST(verify_validity, non_manifold_boundary_is_named) {
  // Two tets that touch only at vertex 0: each closed, together pinched at 0.
  MeshData m;
  m.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1};
  m.tets = {0, 1, 2, 3, 0, 4, 6, 5};
  auto results = verify_mesh(m, nullptr, tetverify::VerifyRequest{});
  const auto& r = result(results, "closed_boundary");
  EXPECT_FALSE(r.passed);
  EXPECT_TRUE(names(r, "point", 0));
  EXPECT_EQ(r.count("non_manifold_vertices"), 1);
}

TEST(verify_validity, volume_uses_the_given_input_points) {
  MeshData m = star_mesh();
  MeshData input;
  input.points = m.points;
  input.points.insert(input.points.end(), {2, 2, 2});  // enlarges the hull
  auto results = verify_mesh(m, &input, everything());
  EXPECT_FALSE(result(results, "volume").passed);
  EXPECT_FALSE(result(results, "vertex_set").passed);
  EXPECT_EQ(result(results, "vertex_set").count("input_unused"), 1);
}

TEST(verify_validity, random_tets_are_reported_not_crashed_on) {
  std::mt19937 rng(12);
  for (int round = 0; round < 200; ++round) {
    MeshData m;
    for (int i = 0; i < 3 * 8; ++i) m.points.push_back(static_cast<double>(rng() % 3));
    int tets = 1 + static_cast<int>(rng() % 6);
    for (int i = 0; i < 4 * tets; ++i) m.tets.push_back(static_cast<int>(rng() % 8) + (round % 7 == 0 && i == 2));
    if (round % 3 == 0) m.neighbors.assign(4 * tets + round % 2, static_cast<int>(rng() % 3) - 1);
    if (round % 5 == 0) m.trifaces = {0, 1, 2, 7, 8, 9};
    tetverify::VerifyRequest req = everything();
    req.max_radius_edge = 1;
    req.max_volume = 0.5;
    req.max_offenders = 3;
    auto results = verify_mesh(m, nullptr, req);
    for (const auto& r : results) {
      EXPECT_LE(r.offenders.size(), 3u) << r.name;
      EXPECT_GE(r.failures, r.offenders.size()) << r.name;
      EXPECT_EQ(r.passed, r.failures == 0) << r.name;
    }
    bool bad_index = std::any_of(m.tets.begin(), m.tets.end(), [](int v) { return v < 0 || v > 7; });
    if (bad_index) {
      EXPECT_FALSE(result(results, "indices").passed) << round;
    }
  }
}

TEST(verify_validity, text_and_json_use_the_file_numbering) {
  MeshData m = star_mesh();
  std::swap(m.tets[4 * 2 + 0], m.tets[4 * 2 + 1]);
  auto results = verify_mesh(m, nullptr, tetverify::VerifyRequest{});
  std::string text = tetverify::to_text(results, 1);
  EXPECT_NE(text.find("FAIL  orientation"), std::string::npos) << text;
  EXPECT_NE(text.find("tet 3 [2 1 5 4]"), std::string::npos) << text;
  std::string json = tetverify::to_json(results, 1);
  EXPECT_NE(json.find("\"passed\": false"), std::string::npos);
  EXPECT_NE(json.find("\"kind\": \"tet\", \"id\": 3"), std::string::npos) << json;
}

}  // namespace

namespace {

// Screens before the checks: non-finite mesh points are one failed check, a malformed input
// PLC is an input error (it crashed the PLC checks before).
TEST(verify_validity, non_finite_point_is_the_one_failed_check) {
  for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    MeshData m = star_mesh();
    m.points[3 * 2 + 1] = bad;
    auto results = verify_mesh(m, nullptr, everything());
    ASSERT_EQ(results.size(), 1u);
    EXPECT_EQ(results[0].name, "coordinates");
    EXPECT_FALSE(results[0].passed);
    ASSERT_EQ(results[0].offenders.size(), 1u);
    EXPECT_EQ(results[0].offenders[0].id, 2);
  }
}

TEST(verify_validity, malformed_input_plc_is_an_input_error) {
  const MeshData m = star_mesh();
  MeshData plc;
  plc.points = m.points;
  plc.facets.push_back({{{0, 1, 999}}, {}});
  try {
    verify_mesh(m, &plc, everything());
    ADD_FAILURE() << "no error";
  } catch (const tetmesh::Error& e) {
    EXPECT_EQ(e.kind(), tetmesh::ErrorKind::Input);
    EXPECT_NE(std::string(e.what()).find("refers to point 999"), std::string::npos) << e.what();
  }
  plc.facets[0].polygons[0] = {0, 1, 2};
  plc.points[4] = std::nan("");
  EXPECT_THROW(verify_mesh(m, &plc, everything()), tetmesh::Error);
}

}  // namespace
