// Output of tetrahedralize() for point sets: faces, edges, neighbours, -o2, markers,
// attributes, duplicates (-J), numbering (-z) and statistics lines.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <set>

#include "delaunay/tet_mesh.h"
#include "output/edges.h"
#include "output/faces.h"
#include "output/neighbors.h"
#include "tetmesh/error.h"
#include "tetmesh/tetrahedralize.h"
#include "unit/delaunay/point_sets.h"

namespace tetmesh {
namespace {

MeshData input_points(std::vector<double> p, int first_number = 1) {
  MeshData in;
  in.first_number = first_number;
  in.points = std::move(p);
  return in;
}

const double* pt(const MeshData& m, int v) { return &m.points[3 * static_cast<std::size_t>(v)]; }

std::array<int, 3> sorted(std::array<int, 3> f) {
  std::sort(f.begin(), f.end());
  return f;
}

std::size_t count_boundary(const std::vector<int>& nbrs) {
  return static_cast<std::size_t>(std::count(nbrs.begin(), nbrs.end(), -1));
}

// Without -n/-f/-e/-o2 the hull faces come from a per-tet hull mask, not from neighbours: the
// .face and .ele contents must be exactly those of a run that also builds neighbours (same
// faces, same order), here on a small set, a degenerate one and one big enough for two parts.
TEST(PointSetOutput, HullMaskPathGivesTheSameFacesAsTheNeighbourPath) {
  for (const auto& points : {testing::uniform_points(300, 3), testing::lattice_points(6),
                             testing::uniform_points(60000, 4)}) {
    const MeshData plain = tetrahedralize("Q", input_points(points));
    const MeshData with_neighbors = tetrahedralize("nQ", input_points(points));
    EXPECT_TRUE(plain.neighbors.empty());
    ASSERT_EQ(plain.tets, with_neighbors.tets);
    EXPECT_EQ(plain.trifaces, with_neighbors.trifaces);
    EXPECT_EQ(plain.triface_markers, with_neighbors.triface_markers);
    EXPECT_EQ(plain.point_markers, with_neighbors.point_markers);
    EXPECT_EQ(plain.num_trifaces(), count_boundary(with_neighbors.neighbors));
  }
}

TEST(PointSetOutput, HullFacesPointInwardAndMatchTheBoundaryOfTheTets) {
  const MeshData out = tetrahedralize("nQ", input_points(testing::uniform_points(300, 1)));
  ASSERT_EQ(out.corners_per_tet, 4);
  EXPECT_EQ(out.num_trifaces(), count_boundary(out.neighbors));
  EXPECT_EQ(out.triface_markers, std::vector<int>(out.num_trifaces(), 1));
  std::set<std::array<int, 3>> boundary;
  for (std::size_t t = 0; t < out.num_tets(); ++t)
    for (int f = 0; f < 4; ++f)
      if (out.neighbors[4 * t + f] < 0) {
        std::array<int, 3> s;
        for (int k = 0; k < 3; ++k) s[k] = out.tets[4 * t + output::kFaceCorners[f][k]];
        boundary.insert(sorted(s));
      }
  for (std::size_t f = 0; f < out.num_trifaces(); ++f) {
    const int* c = &out.trifaces[3 * f];
    EXPECT_EQ(boundary.count(sorted({c[0], c[1], c[2]})), 1u);
    for (std::size_t i = 0; i < out.num_points(); ++i)
      ASSERT_GE(delaunay::positive_orient(pt(out, c[0]), pt(out, c[1]), pt(out, c[2]), &out.points[3 * i]), 0)
          << "face " << f << " does not face the inside";
  }
}

TEST(PointSetOutput, AllFacesOnceWithInteriorMarkerZero) {
  const MeshData out = tetrahedralize("fnQ", input_points(testing::uniform_points(300, 2)));
  const std::size_t hull = count_boundary(out.neighbors);
  EXPECT_EQ(out.num_trifaces(), (4 * out.num_tets() + hull) / 2);
  std::set<std::array<int, 3>> seen;
  for (std::size_t f = 0; f < out.num_trifaces(); ++f)
    EXPECT_TRUE(seen.insert(sorted({out.trifaces[3 * f], out.trifaces[3 * f + 1], out.trifaces[3 * f + 2]})).second);
  EXPECT_EQ(static_cast<std::size_t>(std::count(out.triface_markers.begin(), out.triface_markers.end(), 1)), hull);
  EXPECT_EQ(static_cast<std::size_t>(std::count(out.triface_markers.begin(), out.triface_markers.end(), 0)),
            out.num_trifaces() - hull);
}

TEST(PointSetOutput, EdgesSatisfyEulerAndHullEdgesAreMarked) {
  const MeshData out = tetrahedralize("feQ", input_points(testing::clustered_points(400, 3)));
  const long v = static_cast<long>(out.num_points()), e = static_cast<long>(out.num_edges());
  const long f = static_cast<long>(out.num_trifaces()), t = static_cast<long>(out.num_tets());
  EXPECT_EQ(v - e + f - t, 1);
  std::set<std::pair<int, int>> hull_edges, all;
  for (std::size_t i = 0; i < out.num_trifaces(); ++i) {
    if (out.triface_markers[i] != 1) continue;
    for (int k = 0; k < 3; ++k) {
      const int a = out.trifaces[3 * i + k], b = out.trifaces[3 * i + (k + 1) % 3];
      hull_edges.insert({std::min(a, b), std::max(a, b)});
    }
  }
  ASSERT_EQ(out.edge_markers.size(), out.num_edges());
  for (std::size_t i = 0; i < out.num_edges(); ++i) {
    const std::pair<int, int> key = {std::min(out.edges[2 * i], out.edges[2 * i + 1]),
                                     std::max(out.edges[2 * i], out.edges[2 * i + 1])};
    EXPECT_TRUE(all.insert(key).second) << "edge listed twice";
    EXPECT_EQ(out.edge_markers[i], hull_edges.count(key) ? 1 : 0);
  }
}

TEST(PointSetOutput, NeighbourIIsOppositeCornerI) {
  const MeshData out = tetrahedralize("nQ", input_points(testing::lattice_points(5)));
  EXPECT_EQ(out.neighbors, output::compute_neighbors(out.tets));
  for (std::size_t t = 0; t < out.num_tets(); ++t)
    for (int i = 0; i < 4; ++i) {
      const int n = out.neighbors[4 * t + i];
      if (n < 0) continue;
      const int* w = &out.tets[4 * static_cast<std::size_t>(n)];
      EXPECT_EQ(std::find(w, w + 4, out.tets[4 * t + i]), w + 4) << "corner " << i << " is on the shared face";
    }
}

TEST(PointSetOutput, SecondOrderAddsSharedExactMidpoints) {
  MeshData in = input_points(testing::uniform_points(100, 4));
  in.num_point_attributes = 1;
  for (std::size_t i = 0; i < 100; ++i) in.point_attributes.push_back(double(i));
  const MeshData lin = tetrahedralize("eQ", in);
  const MeshData out = tetrahedralize("o2Q", in);
  ASSERT_EQ(out.corners_per_tet, 10);
  EXPECT_EQ(out.num_points(), 100 + lin.num_edges());
  EXPECT_EQ(out.point_attributes.size(), out.num_points());
  std::map<std::pair<int, int>, int> node_of_edge;
  for (std::size_t t = 0; t < out.num_tets(); ++t) {
    const int* c = &out.tets[10 * t];
    for (int k = 0; k < 6; ++k) {
      const int a = c[output::kSecondOrderEdges[k][0]], b = c[output::kSecondOrderEdges[k][1]], m = c[4 + k];
      ASSERT_GE(m, 100);
      for (int x = 0; x < 3; ++x) EXPECT_EQ(pt(out, m)[x], 0.5 * (pt(out, a)[x] + pt(out, b)[x]));
      EXPECT_EQ(out.point_attributes[static_cast<std::size_t>(m)], 0.5 * (a + b));
      auto [it, fresh] = node_of_edge.insert({{std::min(a, b), std::max(a, b)}, m});
      if (!fresh) {
        EXPECT_EQ(it->second, m) << "one edge, two midpoints";
      }
    }
  }
  EXPECT_EQ(node_of_edge.size(), lin.num_edges());
}

// Debian tetgen 1.5 -o2 (checked on its output): extra nodes 5..10 are the midpoints of
// corners 3-4, 1-4, 1-2, 2-3, 2-4, 1-3, numbered in order of first use, tet by tet.
TEST(PointSetOutput, SecondOrderNodeOrderIsTetgens) {
  const MeshData in = input_points(testing::uniform_points(60, 9));
  const MeshData out = tetrahedralize("o2Q", in);
  ASSERT_EQ(out.corners_per_tet, 10);
  const int expected[6][2] = {{2, 3}, {0, 3}, {0, 1}, {1, 2}, {1, 3}, {0, 2}};
  int next = 60;
  for (std::size_t t = 0; t < out.num_tets(); ++t) {
    const int* c = &out.tets[10 * t];
    for (int k = 0; k < 6; ++k) {
      const int a = c[expected[k][0]], b = c[expected[k][1]], m = c[4 + k];
      for (int x = 0; x < 3; ++x)
        ASSERT_EQ(pt(out, m)[x], 0.5 * (pt(out, a)[x] + pt(out, b)[x])) << "tet " << t << " node " << 5 + k;
      ASSERT_LE(m, next) << "midpoints are numbered in order of first use";
      if (m == next) ++next;
    }
  }
  EXPECT_EQ(static_cast<std::size_t>(next), out.num_points());
}

TEST(PointSetOutput, PointMarkersHullOneInsideZeroInputKept) {
  MeshData in = input_points(testing::uniform_points(200, 5));
  in.point_markers.assign(200, 0);
  in.point_markers[7] = 42;
  const MeshData out = tetrahedralize("Q", in);
  std::set<int> hull;
  for (int v : out.trifaces) hull.insert(v);
  ASSERT_EQ(out.point_markers.size(), out.num_points());
  for (int v = 0; v < 200; ++v) {
    const int expected = v == 7 ? 42 : hull.count(v) ? 1 : 0;
    EXPECT_EQ(out.point_markers[static_cast<std::size_t>(v)], expected) << "point " << v;
  }
}

TEST(PointSetOutput, DuplicatesJettisonedUnlessJ) {
  std::vector<double> p = testing::uniform_points(50, 6);
  for (int k = 0; k < 3; ++k) p.push_back(p[3 * 10 + k]);  // point 50 = point 10
  const MeshData dropped = tetrahedralize("Q", input_points(p));
  EXPECT_EQ(dropped.num_points(), 50u);
  const MeshData kept = tetrahedralize("JQ", input_points(p));
  EXPECT_EQ(kept.num_points(), 51u);
  EXPECT_EQ(std::count(kept.tets.begin(), kept.tets.end(), 50), 0);
  EXPECT_EQ(dropped.tets, kept.tets);  // the duplicate was last, so no index moves
}

TEST(PointSetOutput, NumberingFollowsInputUnlessZ) {
  EXPECT_EQ(tetrahedralize("Q", input_points(testing::uniform_points(20, 7), 1)).first_number, 1);
  EXPECT_EQ(tetrahedralize("Q", input_points(testing::uniform_points(20, 7), 0)).first_number, 0);
  EXPECT_EQ(tetrahedralize("zQ", input_points(testing::uniform_points(20, 7), 1)).first_number, 0);
}

TEST(PointSetOutput, SameInputSameOutput) {
  const MeshData in = input_points(testing::lattice_points(6));
  const MeshData a = tetrahedralize("fennQ", in), b = tetrahedralize("fennQ", in);
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.trifaces, b.trifaces);
  EXPECT_EQ(a.edges, b.edges);
  EXPECT_EQ(a.neighbors, b.neighbors);
}

std::vector<std::string> log_of(const std::string& switches, const MeshData& in) {
  std::vector<std::string> lines;
  tetrahedralize(switches, in, [&](std::string_view l) { lines.emplace_back(l); });
  return lines;
}

bool has_line(const std::vector<std::string>& lines, const std::string& text) {
  return std::find(lines.begin(), lines.end(), text) != lines.end();
}

TEST(PointSetStatistics, TetgenLikeLinesWithCounts) {
  const MeshData in = input_points({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.3, 0.3, 0.3});
  const auto lines = log_of("", in);
  EXPECT_TRUE(has_line(lines, "Delaunizing vertices..."));
  EXPECT_TRUE(has_line(lines, "  Mesh points: 5"));
  EXPECT_TRUE(has_line(lines, "  Mesh tetrahedra: 4"));
  EXPECT_TRUE(has_line(lines, "  Mesh faces: 10"));
  EXPECT_TRUE(has_line(lines, "  Mesh edges: 10"));
  EXPECT_TRUE(has_line(lines, "  Convex hull faces: 4"));
  EXPECT_TRUE(log_of("Q", in).empty());
}

TEST(PointSetStatistics, VerboseListsDuplicates) {
  const MeshData in = input_points({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0});
  const auto quiet = log_of("", in);
  const auto verbose = log_of("V", in);
  const auto mentions = [](const std::vector<std::string>& l) {
    return std::count_if(l.begin(), l.end(), [](const std::string& s) {
      return s.find("point 5 coincides with point 2") != std::string::npos;
    });
  };
  EXPECT_EQ(mentions(quiet), 0);
  EXPECT_EQ(mentions(verbose), 1);
}

TEST(PointSetErrors, FlatInputsAreInputErrors) {
  std::vector<double> plane;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) plane.insert(plane.end(), {double(i), double(j), 0.0});
  for (const auto& p : {std::vector<double>{0, 0, 0, 1, 1, 1}, plane}) {
    try {
      tetrahedralize("Q", input_points(p));
      ADD_FAILURE() << "no error";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Input) << e.what();
    }
  }
}

}  // namespace
}  // namespace tetmesh
