// CdtMesh::find_face and find_edge against a brute-force list of the mesh's faces and edges:
// every face is found from any order of its corners (the handle is on one of its two sides),
// every triple that is no face is not, edges likewise. Random points and a grid (cospherical
// points, many tets around an edge).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <random>
#include <set>
#include <vector>

#include "cdt/cdt_mesh.h"

namespace tetmesh::cdt {
namespace {

using Triple = std::array<VertexId, 3>;

Triple sorted(VertexId a, VertexId b, VertexId c) {
  Triple t{a, b, c};
  std::sort(t.begin(), t.end());
  return t;
}

void expect_queries_match(const std::vector<double>& points) {
  CdtMesh mesh(points);
  const delaunay::TetMesh& tets = mesh.tets();
  std::set<Triple> faces;
  std::set<std::pair<VertexId, VertexId>> edges;
  std::vector<Triple> candidates;  // faces, and triples of nearby vertices that may be none
  for (std::size_t s = 0; s < tets.num_slots(); ++s) {
    const TetId t = static_cast<TetId>(s);
    if (tets.is_dead(t) || tets.is_ghost(t)) continue;
    const VertexId* c = tets.vertices(t);
    for (int f = 0; f < 4; ++f) {
      const Triple face = sorted(c[(f + 1) % 4], c[(f + 2) % 4], c[(f + 3) % 4]);
      faces.insert(face);
      candidates.push_back(face);
      // The two corners of the face opposite f's corner with the apex of the tet across it.
      const TetId across = delaunay::tet_of(tets.neighbor(t, f));
      for (int k = 0; k < 4; ++k) {
        const VertexId x = tets.vertices(across)[k];
        if (x >= 0 && x != face[0] && x != face[1] && x != face[2]) {
          candidates.push_back(sorted(face[0], c[f], x));
          candidates.push_back(sorted(face[1], face[2], x));
        }
      }
    }
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) edges.insert(std::minmax(c[i], c[j]));
  }
  std::size_t found = 0, absent = 0;
  for (const Triple& q : candidates) {
    Triple order = q;
    const bool is_face = faces.count(q) > 0;
    do {
      const FaceHandle h = mesh.find_face(order[0], order[1], order[2]);
      ASSERT_EQ(h != delaunay::kNoFace, is_face) << q[0] << " " << q[1] << " " << q[2];
      if (!is_face) continue;
      const VertexId* c = tets.vertices(delaunay::tet_of(h));
      const int f = delaunay::face_of(h);
      EXPECT_EQ(sorted(c[(f + 1) % 4], c[(f + 2) % 4], c[(f + 3) % 4]), q);
    } while (std::next_permutation(order.begin(), order.end()));
    (is_face ? found : absent) += 1;
    EXPECT_EQ(mesh.find_edge(q[0], q[1]), edges.count(std::minmax(q[0], q[1])) > 0);
  }
  EXPECT_GT(found, 100u);
  EXPECT_GT(absent, 100u);
}

TEST(CdtMeshQueries, FindFaceAndEdgeOnRandomPoints) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<double> points(3 * 300);
  for (double& x : points) x = u(rng);
  expect_queries_match(points);
}

TEST(CdtMeshQueries, FindFaceAndEdgeOnAGrid) {
  std::vector<double> points;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j)
      for (int k = 0; k < 5; ++k) points.insert(points.end(), {1.0 * i, 1.0 * j, 1.0 * k});
  expect_queries_match(points);
}

}  // namespace
}  // namespace tetmesh::cdt
