// tetmesh -T and tetcheck --tolerance apply one -T rule (plc/facet_plane.h), so at the threshold
// they agree: a facet tetmesh -pT accepts is accepted by tetcheck --tolerance T. They used to pick
// the reference triangle of the v / l^3 rule each their own way (tetmesh by the normal's 1-norm,
// tetcheck by its 2-norm), and on this prism's top they picked different ones.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "plc/facet_plane.h"
#include "tetmesh/error.h"
#include "tetmesh/tetrahedralize.h"
#include "tetverify/verify_mesh.h"

namespace {

using tetmesh::MeshData;

// A pentagonal prism whose top a, d, c2, b, c1 is bent: a (0,0,0) and b (4,0,0) span the
// x axis; c1 (2, 1.0001, 0) and c2 (3.6, -1, 0.001) make triangles with them whose normals are
// (0, 0, 4.0004) and (0, -0.004, -4): the 1-norm prefers c2, the 2-norm c1. d lies on the plane
// of a, b, c2, 0.00099 off that of a, b, c1, and with a short edge to c1. So with tetmesh's
// triangle (a, b, c2) the worst point is c1 (v / l^3 = 3.62e-5); with (a, b, c1) it is d
// (4.29e-5), and d is farther than T x (box diagonal) off, so distance does not save it. The
// sides are vertical (exactly planar) and the bottom is at z = -1.
MeshData bent_prism() {
  const double top[5][3] = {{0, 0, 0}, {2, -0.99, 0.00099}, {3.6, -1, 0.001}, {4, 0, 0}, {2, 1.0001, 0}};
  MeshData m;
  for (const auto& p : top) m.points.insert(m.points.end(), {p[0], p[1], p[2]});
  for (const auto& p : top) m.points.insert(m.points.end(), {p[0], p[1], -1.0});
  m.facets.push_back(tetmesh::Facet{{{0, 1, 2, 3, 4}}, {}});
  m.facets.push_back(tetmesh::Facet{{{5, 9, 8, 7, 6}}, {}});
  for (int i = 0; i < 5; ++i) {
    const int j = (i + 1) % 5;
    m.facets.push_back(tetmesh::Facet{{{i, j, j + 5, i + 5}}, {}});
  }
  return m;
}

// The top's v / l^3 by the shared rule.
double top_flatness(const MeshData& m) {
  const std::vector<int> vertices = tetmesh::plc::facet_vertices(m.facets[0].polygons);
  tetmesh::plc::FacetPlane plane;
  EXPECT_TRUE(tetmesh::plc::find_facet_plane(m.points, vertices, plane));
  return tetmesh::plc::facet_flatness(m.points, vertices, plane).worst_ratio;
}

std::string switches_with_T(double t) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "pQT%.17g", t);
  return buf;
}

std::vector<tetverify::CheckResult> check(const MeshData& mesh, const MeshData& in, double t) {
  tetverify::VerifyRequest req;
  req.tolerance = t;
  return tetverify::verify_mesh(mesh, &in, req);
}

long count(const std::vector<tetverify::CheckResult>& results, const std::string& check_name,
           const std::string& counter) {
  for (const auto& r : results)
    if (r.name == check_name)
      for (const auto& c : r.counts)
        if (c.first == counter) return c.second;
  return -1;
}

TEST(tolerance_threshold, tetcheck_accepts_what_tetmesh_T_accepts_at_the_threshold) {
  const MeshData in = bent_prism();
  const double t = top_flatness(in);
  ASSERT_GT(t, 3e-5);
  ASSERT_LT(t, 4e-5);
  // Between the two triangles' ratios: tetmesh accepts, tetcheck refused before.
  for (double tol : {t, std::nextafter(t, 1.0), 4e-5}) {
    SCOPED_TRACE(tol);
    const MeshData mesh = tetmesh::tetrahedralize(switches_with_T(tol), in);
    const auto results = check(mesh, in, tol);
    EXPECT_TRUE(tetverify::all_passed(results)) << tetverify::to_text(results, 0);
    EXPECT_EQ(count(results, "conformity", "facets_not_planar"), 0);
    EXPECT_EQ(count(results, "conformity", "facets_planar_by_flatness"), 1);
  }
  // Just below, both refuse: tetmesh the input, tetcheck the top as not planar (the distance
  // rule alone does not accept it either).
  const double below = std::nextafter(t, 0.0);
  EXPECT_THROW(tetmesh::tetrahedralize(switches_with_T(below), in), tetmesh::Error);
  const MeshData mesh = tetmesh::tetrahedralize(switches_with_T(t), in);
  const auto results = check(mesh, in, below);
  EXPECT_FALSE(tetverify::all_passed(results));
  EXPECT_EQ(count(results, "conformity", "facets_not_planar"), 1) << tetverify::to_text(results, 0);
}

}  // namespace
