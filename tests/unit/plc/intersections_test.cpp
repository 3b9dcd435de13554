#include "plc/intersections.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "plc/triangle_intersection.h"

namespace tetmesh::plc {
namespace {

// Two triangles given by coordinates; equal ids mark shared corners.
struct Pair {
  std::array<std::array<double, 3>, 3> p, q;
  std::array<int, 3> p_ids{0, 1, 2}, q_ids{3, 4, 5};
};

TriangleContact contact(const Pair& pair) {
  const double* p[3] = {pair.p[0].data(), pair.p[1].data(), pair.p[2].data()};
  const double* q[3] = {pair.q[0].data(), pair.q[1].data(), pair.q[2].data()};
  TriangleContact forward = triangle_contact(p, pair.p_ids.data(), q, pair.q_ids.data());
  // The answer must not depend on which triangle comes first.
  EXPECT_EQ(forward, triangle_contact(q, pair.q_ids.data(), p, pair.p_ids.data()));
  return forward;
}

const std::array<std::array<double, 3>, 3> kFloor = {{{0, 0, 0}, {2, 0, 0}, {0, 2, 0}}};

TEST(TriangleContact, EdgePiercingTheInteriorCrosses) {
  Pair pair{kFloor, {{{0.5, 0.5, -1}, {0.5, 0.5, 1}, {-5, -5, 0}}}};
  EXPECT_EQ(contact(pair), TriangleContact::Cross);
}

TEST(TriangleContact, SeparatedByAPlaneIsNone) {
  Pair pair{kFloor, {{{0.5, 0.5, 1}, {0.5, 0.6, 1}, {-5, -5, 0.5}}}};
  EXPECT_EQ(contact(pair), TriangleContact::None);
}

TEST(TriangleContact, CrossingTheLineButMissingTheTriangleIsNone) {
  // q's plane crosses p's plane along x = 3, outside p.
  Pair pair{kFloor, {{{3, 0, -1}, {3, 0, 1}, {3, 1, 0}}}};
  EXPECT_EQ(contact(pair), TriangleContact::None);
}

TEST(TriangleContact, VertexOnTheInteriorTouches) {
  Pair pair{kFloor, {{{0.5, 0.5, 0}, {0.5, 0.5, 1}, {1, 0, 1}}}};
  EXPECT_EQ(contact(pair), TriangleContact::Touch);
}

TEST(TriangleContact, VertexOnAnEdgeTouches) {
  Pair pair{kFloor, {{{1, 0, 0}, {1, -1, 1}, {1, 1, 1}}}};
  EXPECT_EQ(contact(pair), TriangleContact::Touch);
}

TEST(TriangleContact, EdgesCrossingAtOnePointTouch) {
  // q lies in the plane x = 1; its edge from (1,-1,1) to (1,1,-1) crosses p's edge at (1,0,0).
  Pair pair{kFloor, {{{1, -1, 1}, {1, 1, -1}, {1, -3, -3}}}};
  EXPECT_EQ(contact(pair), TriangleContact::Touch);
}

TEST(TriangleContact, CoplanarOverlapOverlaps) {
  Pair pair{kFloor, {{{1, 1, 0}, {-1, 1, 0}, {1, -1, 0}}}};
  EXPECT_EQ(contact(pair), TriangleContact::Overlap);
}

TEST(TriangleContact, CoplanarContainedOverlaps) {
  Pair pair{kFloor, {{{0.1, 0.1, 0}, {0.5, 0.1, 0}, {0.1, 0.5, 0}}}};
  EXPECT_EQ(contact(pair), TriangleContact::Overlap);
}

TEST(TriangleContact, CoplanarApartIsNone) {
  Pair pair{kFloor, {{{3, 3, 0}, {4, 3, 0}, {3, 4, 0}}}};
  EXPECT_EQ(contact(pair), TriangleContact::None);
}

TEST(TriangleContact, CoplanarTJunctionTouches) {
  // q's corner lies inside p's edge on the x axis; q is below it.
  Pair pair{kFloor, {{{1, 0, 0}, {2, -1, 0}, {0, -1, 0}}}};
  EXPECT_EQ(contact(pair), TriangleContact::Touch);
}

TEST(TriangleContact, SharedEdgeOppositeSidesIsNone) {
  Pair pair{kFloor, {{{0, 0, 0}, {2, 0, 0}, {1, -1, 0}}}};
  pair.q_ids = {0, 1, 5};
  EXPECT_EQ(contact(pair), TriangleContact::None);
}

TEST(TriangleContact, SharedEdgeSameSideOverlaps) {
  Pair pair{kFloor, {{{0, 0, 0}, {2, 0, 0}, {1, 0.1, 0}}}};
  pair.q_ids = {0, 1, 5};
  EXPECT_EQ(contact(pair), TriangleContact::Overlap);
}

TEST(TriangleContact, SharedEdgeSameSideWiderOverlaps) {
  // q's third corner is outside p, but q still covers p near the shared edge.
  Pair pair{kFloor, {{{0, 0, 0}, {2, 0, 0}, {5, 5, 0}}}};
  pair.q_ids = {0, 1, 5};
  EXPECT_EQ(contact(pair), TriangleContact::Overlap);
}

TEST(TriangleContact, SharedEdgeNotCoplanarIsNone) {
  Pair pair{kFloor, {{{0, 0, 0}, {2, 0, 0}, {1, 0.1, 1e-300}}}};
  pair.q_ids = {0, 1, 5};
  EXPECT_EQ(contact(pair), TriangleContact::None);
}

TEST(TriangleContact, SameTriangleInTwoFacetsOverlaps) {
  Pair pair{kFloor, {{{2, 0, 0}, {0, 2, 0}, {0, 0, 0}}}};
  pair.q_ids = {1, 2, 0};
  EXPECT_EQ(contact(pair), TriangleContact::Overlap);
}

TEST(TriangleContact, SharedVertexOnlyIsNone) {
  Pair pair{kFloor, {{{0, 0, 0}, {0, 0, 1}, {1, -1, 1}}}};
  pair.q_ids = {0, 4, 5};
  EXPECT_EQ(contact(pair), TriangleContact::None);
}

TEST(TriangleContact, SharedVertexButCrossingElsewhereCrosses) {
  Pair pair{kFloor, {{{0, 0, 0}, {1, 0.5, -1}, {1, 0.5, 1}}}};
  pair.q_ids = {0, 4, 5};
  EXPECT_EQ(contact(pair), TriangleContact::Cross);
}

TEST(TriangleContact, SharedVertexWithAnEdgeAlongTheOtherEdgeTouches) {
  // q's edge from the shared corner runs along p's edge and ends inside it.
  Pair pair{kFloor, {{{0, 0, 0}, {1, 0, 0}, {0, 0, 1}}}};
  pair.q_ids = {0, 4, 5};
  EXPECT_EQ(contact(pair), TriangleContact::Touch);
}

TEST(TriangleContact, SharedVertexCoplanarConesOverlapping) {
  Pair pair{kFloor, {{{0, 0, 0}, {1, 0.1, 0}, {3, 3, 0}}}};
  pair.q_ids = {0, 4, 5};
  EXPECT_EQ(contact(pair), TriangleContact::Overlap);
}

TEST(TriangleContact, SharedVertexCoplanarConesApart) {
  Pair pair{kFloor, {{{0, 0, 0}, {-1, 0, 0}, {-1, -1, 0}}}};
  pair.q_ids = {0, 4, 5};
  EXPECT_EQ(contact(pair), TriangleContact::None);
}

TEST(TriangleContact, SharedVertexCoplanarThinWedgeInsideOverlaps) {
  // Neither of q's other corners is inside p's closed cone boundary at a shared edge, yet q's
  // edges from the shared corner both run inside p.
  Pair pair{kFloor, {{{0, 0, 0}, {0.5, 0.4, 0}, {0.4, 0.5, 0}}}};
  pair.q_ids = {0, 4, 5};
  EXPECT_EQ(contact(pair), TriangleContact::Overlap);
}

TEST(TriangleContact, NearlyCoplanarCrossingIsExact) {
  // q dips 1e-30 below p's plane at one corner only: an exact test sees a touch-free crossing
  // of the plane through p's interior.
  Pair pair{kFloor, {{{0.5, 0.5, -1e-30}, {0.7, 0.5, 1e-30}, {0.5, 0.7, 1e-30}}}};
  EXPECT_EQ(contact(pair), TriangleContact::Cross);
  Pair above{kFloor, {{{0.5, 0.5, 1e-300}, {0.7, 0.5, 1e-30}, {0.5, 0.7, 1e-30}}}};
  EXPECT_EQ(contact(above), TriangleContact::None);
}

// Small integer grids make every degenerate case common: shared corners, coplanar pairs,
// vertices on edges. The contact must not depend on the order of either triangle's corners.
TEST(TriangleContact, GridTrianglesDoNotDependOnCornerOrder) {
  std::vector<std::array<double, 3>> grid;
  for (int x = 0; x < 3; ++x)
    for (int y = 0; y < 3; ++y)
      for (int z = 0; z < 3; ++z) grid.push_back({double(x), double(y), double(z)});
  unsigned state = 12345;
  auto next = [&state](int n) {
    state = state * 1103515245u + 12345u;
    return static_cast<int>((state >> 16) % n);
  };
  auto triangle = [&](std::array<int, 3>& ids) {
    for (;;) {
      ids = {next(27), next(27), next(27)};
      const double* p[3] = {grid[ids[0]].data(), grid[ids[1]].data(), grid[ids[2]].data()};
      bool flat = true;
      for (int k = 0; k < 3 && flat; ++k) {
        double a[2] = {p[0][(k + 1) % 3], p[0][(k + 2) % 3]};
        double b[2] = {p[1][(k + 1) % 3], p[1][(k + 2) % 3]};
        double c[2] = {p[2][(k + 1) % 3], p[2][(k + 2) % 3]};
        flat = (b[0] - a[0]) * (c[1] - a[1]) == (b[1] - a[1]) * (c[0] - a[0]);
      }
      if (!flat) return;
    }
  };
  int counts[4] = {0, 0, 0, 0};
  for (int trial = 0; trial < 10000; ++trial) {
    std::array<int, 3> a, b;
    triangle(a);
    triangle(b);
    auto run = [&](const std::array<int, 3>& x, const std::array<int, 3>& y) {
      const double* p[3] = {grid[x[0]].data(), grid[x[1]].data(), grid[x[2]].data()};
      const double* q[3] = {grid[y[0]].data(), grid[y[1]].data(), grid[y[2]].data()};
      return triangle_contact(p, x.data(), q, y.data());
    };
    TriangleContact expected = run(a, b);
    ++counts[static_cast<int>(expected)];
    for (int r = 0; r < 6; ++r) {
      std::array<int, 3> pa = {a[r % 3], a[(r + 1 + r / 3) % 3], a[(r + 2 - r / 3) % 3]};
      std::array<int, 3> pb = {b[(r + 1) % 3], b[r % 3], b[(r + 2) % 3]};
      ASSERT_EQ(run(pa, pb), expected) << "trial " << trial << " order " << r;
      ASSERT_EQ(run(pb, pa), expected) << "trial " << trial << " order " << r;
    }
  }
  // The grid yields every kind many times, so the invariance above is exercised on each.
  for (int kind = 0; kind < 4; ++kind)
    EXPECT_GT(counts[kind], 50) << to_string(TriangleContact(kind));
}

// --- find_intersections ---------------------------------------------------------------------

struct Surface {
  std::vector<double> points;
  std::vector<FacetTriangle> triangles;
  int add_point(double x, double y, double z) {
    points.insert(points.end(), {x, y, z});
    return static_cast<int>(points.size() / 3 - 1);
  }
};

// A cube with lowest corner lo and the given size as 12 triangles, two per face, each face its
// own facet.
void add_cube(Surface& s, std::array<double, 3> lo, double size, int first_facet) {
  int v[8];
  for (int i = 0; i < 8; ++i)
    v[i] =
        s.add_point(lo[0] + size * (i & 1), lo[1] + size * ((i >> 1) & 1), lo[2] + size * (i >> 2));
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int f = 0; f < 6; ++f) {
    const int* q = faces[f];
    s.triangles.push_back({{v[q[0]], v[q[1]], v[q[2]]}, first_facet + f});
    s.triangles.push_back({{v[q[0]], v[q[2]], v[q[3]]}, first_facet + f});
  }
}

std::vector<Intersection> intersections(const Surface& s, std::size_t max_reports = 0) {
  return find_intersections(s.points.data(), s.points.size() / 3, s.triangles, max_reports);
}

TEST(FindIntersections, CubeHasNone) {
  Surface s;
  add_cube(s, {0, 0, 0}, 1, 0);
  EXPECT_TRUE(intersections(s).empty());
}

TEST(FindIntersections, TwoOverlappingCubesCross) {
  Surface s;
  add_cube(s, {0, 0, 0}, 1, 0);
  add_cube(s, {0.3, 0.4, 0.55}, 1, 6);  // off the face diagonals: edges pierce faces
  std::vector<Intersection> found = intersections(s);
  ASSERT_FALSE(found.empty());
  bool crossed = false;
  for (std::size_t k = 0; k < found.size(); ++k) {
    const Intersection& x = found[k];
    EXPECT_LT(x.triangle_a, x.triangle_b);
    EXPECT_NE(s.triangles[x.triangle_a].facet, s.triangles[x.triangle_b].facet);
    // Every pair is between the two cubes: each cube alone is fine.
    EXPECT_LT(x.triangle_a, 12);
    EXPECT_GE(x.triangle_b, 12);
    if (k > 0) {
      const Intersection& y = found[k - 1];
      EXPECT_TRUE(y.triangle_a < x.triangle_a ||
                  (y.triangle_a == x.triangle_a && y.triangle_b < x.triangle_b));
    }
    crossed = crossed || x.what == "cross";
  }
  EXPECT_TRUE(crossed);
  // max_reports keeps the first pairs of the full, ordered list.
  std::vector<Intersection> first = intersections(s, 3);
  ASSERT_EQ(first.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(first[k].triangle_a, found[k].triangle_a);
    EXPECT_EQ(first[k].triangle_b, found[k].triangle_b);
  }
}

TEST(FindIntersections, CubeWithAFacePushedThroughTheBottom) {
  Surface s;
  add_cube(s, {0, 0, 0}, 1, 0);
  // Corner 7 = (1,1,1) of the top face pushed to below the bottom face (z = 0).
  s.points[3 * 7 + 0] = 0.6;
  s.points[3 * 7 + 1] = 0.6;
  s.points[3 * 7 + 2] = -0.5;
  std::vector<Intersection> found = intersections(s);
  ASSERT_FALSE(found.empty());
  bool bottom_crossed = false;
  for (const Intersection& x : found)
    bottom_crossed = bottom_crossed || (s.triangles[x.triangle_a].facet == 0 && x.what == "cross");
  EXPECT_TRUE(bottom_crossed);
}

TEST(FindIntersections, AgreesWithAllPairs) {
  // Random small triangles in a box: the tree must find exactly the pairs a full scan finds.
  Surface s;
  unsigned state = 777;
  auto uniform = [&state] {
    state = state * 1103515245u + 12345u;
    return ((state >> 8) & 0xffff) / 65536.0;
  };
  for (int t = 0; t < 400; ++t) {
    double cx = uniform() * 4, cy = uniform() * 4, cz = uniform() * 4;
    int v[3];
    for (int& c : v)
      c = s.add_point(cx + uniform() * 0.6, cy + uniform() * 0.6, cz + uniform() * 0.6);
    s.triangles.push_back({{v[0], v[1], v[2]}, t % 7});
  }
  std::vector<Intersection> found = intersections(s);
  std::vector<std::pair<int, int>> expected;
  for (std::size_t i = 0; i < s.triangles.size(); ++i) {
    for (std::size_t j = i + 1; j < s.triangles.size(); ++j) {
      const FacetTriangle &a = s.triangles[i], &b = s.triangles[j];
      if (a.facet == b.facet) continue;
      const double* p[3] = {&s.points[3 * a.v[0]], &s.points[3 * a.v[1]], &s.points[3 * a.v[2]]};
      const double* q[3] = {&s.points[3 * b.v[0]], &s.points[3 * b.v[1]], &s.points[3 * b.v[2]]};
      if (triangle_contact(p, a.v, q, b.v) != TriangleContact::None)
        expected.emplace_back(int(i), int(j));
    }
  }
  ASSERT_GT(expected.size(), 20u);
  ASSERT_EQ(found.size(), expected.size());
  for (std::size_t k = 0; k < found.size(); ++k) {
    EXPECT_EQ(found[k].triangle_a, expected[k].first);
    EXPECT_EQ(found[k].triangle_b, expected[k].second);
  }
}

TEST(FindIntersections, TrianglesOfOneFacetAreNotCompared) {
  Surface s;
  int a = s.add_point(0, 0, 0), b = s.add_point(2, 0, 0), c = s.add_point(0, 2, 0);
  int d = s.add_point(1, 1, 0), e = s.add_point(-1, 1, 0), f = s.add_point(1, -1, 0);
  s.triangles = {{{a, b, c}, 0}, {{d, e, f}, 0}};
  EXPECT_TRUE(intersections(s).empty());
  s.triangles[1].facet = 1;
  ASSERT_EQ(intersections(s).size(), 1u);
  EXPECT_EQ(intersections(s)[0].what, "overlap");
}

// The octahedron |x|+|y|+|z| = 1 with every face split into 4^level triangles, each triangle a
// facet of its own; on_sphere pushes the vertices out to the unit sphere.
Surface subdivided_octahedron(int level, bool on_sphere) {
  Surface s;
  std::map<std::array<long, 3>, int> index;
  const long n = 1L << level;
  auto vertex = [&](long i, long j, long k, int sx, int sy, int sz) {
    std::array<long, 3> key{sx * i, sy * j, sz * k};
    auto it = index.find(key);
    if (it != index.end()) return it->second;
    double x = double(key[0]) / n, y = double(key[1]) / n, z = double(key[2]) / n;
    if (on_sphere) {
      double r = std::sqrt(x * x + y * y + z * z);
      x /= r, y /= r, z /= r;
    }
    int id = s.add_point(x, y, z);
    index.emplace(key, id);
    return id;
  };
  for (int octant = 0; octant < 8; ++octant) {
    int sx = octant & 1 ? -1 : 1, sy = octant & 2 ? -1 : 1, sz = octant & 4 ? -1 : 1;
    // Barycentric grid i + j + k = n on the face; two triangle kinds per cell.
    for (long i = 0; i < n; ++i) {
      for (long j = 0; i + j < n; ++j) {
        long k = n - i - j;
        int a = vertex(i, j, k, sx, sy, sz), b = vertex(i + 1, j, k - 1, sx, sy, sz);
        int c = vertex(i, j + 1, k - 1, sx, sy, sz);
        s.triangles.push_back({{a, b, c}, static_cast<int>(s.triangles.size())});
        if (i + j + 1 < n) {
          int d = vertex(i + 1, j + 1, k - 2, sx, sy, sz);
          s.triangles.push_back({{b, d, c}, static_cast<int>(s.triangles.size())});
        }
      }
    }
  }
  return s;
}

TEST(FindIntersections, SubdividedOctahedronOnTheSphereHasNone) {
  Surface s = subdivided_octahedron(7, true);
  ASSERT_EQ(s.triangles.size(), 8u * 4 * 4 * 4 * 4 * 4 * 4 * 4);  // 131072
  EXPECT_TRUE(intersections(s, 1).empty());
}

TEST(FindIntersections, FlatSubdividedOctahedronHasNone) {
  // Coplanar neighbours in different facets: shared edges with opposite sides, shared vertices.
  Surface s = subdivided_octahedron(5, false);
  EXPECT_TRUE(intersections(s, 1).empty());
  // Moving a vertex within the plane over its neighbour folds its fan onto the next triangles.
  auto find = [&](double x, double y, double z) {
    for (std::size_t v = 0; v < s.points.size() / 3; ++v)
      if (s.points[3 * v] == x && s.points[3 * v + 1] == y && s.points[3 * v + 2] == z)
        return static_cast<int>(v);
    return -1;
  };
  int v = find(8 / 32.0, 8 / 32.0, 16 / 32.0);
  ASSERT_GE(v, 0);
  s.points[3 * v] = 11 / 32.0;
  s.points[3 * v + 2] = 13 / 32.0;
  std::vector<Intersection> found = intersections(s, 1);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].what, "overlap");
}

}  // namespace
}  // namespace tetmesh::plc
