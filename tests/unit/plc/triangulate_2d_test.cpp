#include "plc/triangulate_2d.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "plc/triangulate_2d_constraints.h"
#include "plc/triangulate_2d_delaunay.h"
#include "plc/triangulate_2d_mesh.h"
#include "predicates/predicates.h"
#include "tetmesh/error.h"

namespace tetmesh::plc {
namespace {

using predicates::incircle;
using predicates::orient2d;

const double* at(const Graph2d& g, int v) { return g.xy.data() + 2 * v; }

int add_vertex(Graph2d& g, double x, double y) {
  g.xy.push_back(x);
  g.xy.push_back(y);
  return static_cast<int>(g.xy.size() / 2 - 1);
}

void add_edge(Graph2d& g, int a, int b) {
  g.edges.push_back(a);
  g.edges.push_back(b);
}

// A closed polygon over the given vertex ids, every side a constraint edge.
void add_loop(Graph2d& g, const std::vector<int>& loop) {
  for (std::size_t i = 0; i < loop.size(); ++i) add_edge(g, loop[i], loop[(i + 1) % loop.size()]);
}

std::vector<int> add_polygon(Graph2d& g, const std::vector<std::pair<double, double>>& corners) {
  std::vector<int> ids;
  for (const auto& [x, y] : corners) ids.push_back(add_vertex(g, x, y));
  add_loop(g, ids);
  return ids;
}

double shoelace(const Graph2d& g, const std::vector<int>& loop) {
  long double twice = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const double* p = at(g, loop[i]);
    const double* q = at(g, loop[(i + 1) % loop.size()]);
    twice += static_cast<long double>(p[0]) * q[1] - static_cast<long double>(q[0]) * p[1];
  }
  return static_cast<double>(twice / 2);
}

double total_area(const Graph2d& g, const std::vector<int>& tris) {
  long double twice = 0;
  for (std::size_t t = 0; t < tris.size(); t += 3) {
    const double* a = at(g, tris[t]);
    const double* b = at(g, tris[t + 1]);
    const double* c = at(g, tris[t + 2]);
    twice += (static_cast<long double>(b[0]) - a[0]) * (static_cast<long double>(c[1]) - a[1]) -
             (static_cast<long double>(b[1]) - a[1]) * (static_cast<long double>(c[0]) - a[0]);
  }
  return static_cast<double>(twice / 2);
}

// Even-odd point-in-polygon (floating point; used on triangle centroids only).
bool inside_loop(const Graph2d& g, const std::vector<int>& loop, double x, double y) {
  bool in = false;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const double* p = at(g, loop[i]);
    const double* q = at(g, loop[j]);
    if ((p[1] > y) != (q[1] > y) && x < (q[0] - p[0]) * (y - p[1]) / (q[1] - p[1]) + p[0]) in = !in;
  }
  return in;
}

std::vector<std::pair<double, double>> centroids(const Graph2d& g, const std::vector<int>& tris) {
  std::vector<std::pair<double, double>> c;
  for (std::size_t t = 0; t < tris.size(); t += 3) {
    double x = 0, y = 0;
    for (int k = 0; k < 3; ++k) x += at(g, tris[t + k])[0] / 3, y += at(g, tris[t + k])[1] / 3;
    c.emplace_back(x, y);
  }
  return c;
}

using Edge = std::pair<int, int>;
Edge undirected(int a, int b) { return {std::min(a, b), std::max(a, b)}; }

// The pieces of every constraint edge between consecutive vertices lying on it.
std::set<Edge> constraint_pieces(const Graph2d& g) {
  std::set<Edge> pieces;
  const int n = static_cast<int>(g.xy.size() / 2);
  for (std::size_t e = 0; e < g.edges.size(); e += 2) {
    const int a = g.edges[e], b = g.edges[e + 1];
    const int axis = at(g, a)[0] != at(g, b)[0] ? 0 : 1;
    std::vector<std::pair<double, int>> on{{at(g, a)[axis], a}, {at(g, b)[axis], b}};
    const double lo = std::min(at(g, a)[axis], at(g, b)[axis]);
    const double hi = std::max(at(g, a)[axis], at(g, b)[axis]);
    for (int v = 0; v < n; ++v)
      if (v != a && v != b && orient2d(at(g, a), at(g, b), at(g, v)) == 0 && lo < at(g, v)[axis] &&
          at(g, v)[axis] < hi)
        on.emplace_back(at(g, v)[axis], v);
    std::sort(on.begin(), on.end());
    for (std::size_t i = 0; i + 1 < on.size(); ++i)
      pieces.insert(undirected(on[i].second, on[i + 1].second));
  }
  return pieces;
}

// Checks what every output must satisfy: indices in range, counterclockwise triangles, each
// directed edge at most once, the constrained Delaunay property (exact incircle) on every
// interior edge that is no constraint piece, and every piece in `must_have` a triangle edge.
void expect_valid_cdt(const Graph2d& g, const std::vector<int>& tris, const std::set<Edge>& pieces,
                      const std::set<Edge>& must_have) {
  ASSERT_EQ(tris.size() % 3, 0u);
  const int n = static_cast<int>(g.xy.size() / 2);
  std::map<Edge, int> apex;  // directed edge -> the third corner of its triangle
  for (std::size_t t = 0; t < tris.size(); t += 3) {
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(tris[t + k] >= 0 && tris[t + k] < n);
    ASSERT_GT(orient2d(at(g, tris[t]), at(g, tris[t + 1]), at(g, tris[t + 2])), 0)
        << "triangle " << t / 3 << " is not counterclockwise";
    for (int k = 0; k < 3; ++k) {
      const Edge e{tris[t + k], tris[t + (k + 1) % 3]};
      ASSERT_TRUE(apex.emplace(e, tris[t + (k + 2) % 3]).second)
          << "edge " << e.first << "-" << e.second << " used twice in one direction";
    }
  }
  std::set<Edge> edges;
  for (const auto& [e, c] : apex) {
    edges.insert(undirected(e.first, e.second));
    const auto twin = apex.find({e.second, e.first});
    if (twin == apex.end() || pieces.count(undirected(e.first, e.second))) continue;
    EXPECT_LE(incircle(at(g, e.first), at(g, e.second), at(g, c), at(g, twin->second)), 0)
        << "edge " << e.first << "-" << e.second << " is not locally Delaunay";
  }
  for (const Edge& p : must_have)
    EXPECT_TRUE(edges.count(p)) << "constraint piece " << p.first << "-" << p.second
                                << " is no triangle edge";
}

void expect_valid_cdt(const Graph2d& g, const std::vector<int>& tris) {
  const std::set<Edge> pieces = constraint_pieces(g);
  expect_valid_cdt(g, tris, pieces, pieces);
}

TEST(Triangulate2d, UnitSquareCocircularCornersGivesTwoTriangles) {
  Graph2d g;
  add_polygon(g, {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const std::vector<int> tris = triangulate_2d(g);
  EXPECT_EQ(tris.size(), 6u);
  EXPECT_DOUBLE_EQ(total_area(g, tris), 1.0);
  expect_valid_cdt(g, tris);
}

// Nothing bounds a region: the fill from outside the hull takes every triangle. With the hull
// as constraints the same points give 2 * interior + boundary - 2 triangles.
TEST(Triangulate2d, WithoutConstraintsEverythingIsOutside) {
  Graph2d g;
  for (const auto& [x, y] :
       std::vector<std::pair<double, double>>{{0, 0}, {3, 0}, {3, 2}, {0, 2}, {1, 1}, {2, 1}})
    add_vertex(g, x, y);
  EXPECT_TRUE(triangulate_2d(g).empty());
  add_loop(g, {0, 1, 2, 3});
  const std::vector<int> tris = triangulate_2d(g);
  EXPECT_EQ(tris.size(), 3u * 6);
  EXPECT_DOUBLE_EQ(total_area(g, tris), 6.0);
  expect_valid_cdt(g, tris);
}

TEST(Triangulate2d, SquareWithSquareHoleFromHolePoint) {
  Graph2d g;
  const auto outer = add_polygon(g, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const auto inner = add_polygon(g, {{1, 1}, {3, 1}, {3, 3}, {1, 3}});
  g.holes = {2, 2};
  const std::vector<int> tris = triangulate_2d(g);
  EXPECT_EQ(tris.size(), 3u * 8);
  EXPECT_DOUBLE_EQ(total_area(g, tris), shoelace(g, outer) - shoelace(g, inner));
  for (const auto& [x, y] : centroids(g, tris)) EXPECT_FALSE(inside_loop(g, inner, x, y));
  expect_valid_cdt(g, tris);
}

TEST(Triangulate2d, SquareHoleWithoutHolePointStaysMeshed) {
  Graph2d g;
  add_polygon(g, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  add_polygon(g, {{1, 1}, {3, 1}, {3, 3}, {1, 3}});
  const std::vector<int> tris = triangulate_2d(g);
  EXPECT_EQ(tris.size(), 3u * 10);
  EXPECT_DOUBLE_EQ(total_area(g, tris), 16.0);
}

TEST(Triangulate2d, LShapeLosesItsNotch) {
  Graph2d g;
  const auto loop = add_polygon(g, {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
  const std::vector<int> tris = triangulate_2d(g);
  EXPECT_EQ(tris.size(), 3u * 4);
  EXPECT_DOUBLE_EQ(total_area(g, tris), shoelace(g, loop));
  EXPECT_DOUBLE_EQ(shoelace(g, loop), 3.0);
  for (const auto& [x, y] : centroids(g, tris)) EXPECT_FALSE(x > 1 && y > 1) << x << " " << y;
  expect_valid_cdt(g, tris);
}

TEST(Triangulate2d, InternalSegmentAndIsolatedVertexAreUsed) {
  Graph2d g;
  add_polygon(g, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const int a = add_vertex(g, 0.5, 1), b = add_vertex(g, 3.5, 3);
  add_edge(g, a, b);
  const int lone = add_vertex(g, 3, 1);
  const std::vector<int> tris = triangulate_2d(g);
  EXPECT_DOUBLE_EQ(total_area(g, tris), 16.0);
  EXPECT_EQ(tris.size(), 3u * (4 + 2 * 3 - 2));
  EXPECT_NE(std::find(tris.begin(), tris.end(), lone), tris.end());
  expect_valid_cdt(g, tris);
}

// A long diagonal of a thin strip crosses many Delaunay edges (and passes through vertex
// (8, 0.8), which splits it).
TEST(Triangulate2d, SegmentCrossingManyDelaunayEdgesIsRecovered) {
  Graph2d g;
  const auto loop = add_polygon(g, {{0, 0}, {10, 0}, {10, 1}, {0, 1}});
  for (int i = 1; i < 10; ++i) add_vertex(g, i, i % 2 ? 0.2 : 0.8);
  add_edge(g, loop[0], loop[2]);
  const std::vector<int> tris = triangulate_2d(g);
  EXPECT_DOUBLE_EQ(total_area(g, tris), 10.0);
  expect_valid_cdt(g, tris);
}

TEST(Triangulate2d, VertexOnConstraintEdgeSplitsIt) {
  Graph2d g;
  add_polygon(g, {{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  const int mid = add_vertex(g, 1, 1);
  add_edge(g, 0, 2);                         // the diagonal through `mid`
  const int bottom = add_vertex(g, 1.5, 0);  // inside boundary edge 0-1
  const std::vector<int> tris = triangulate_2d(g);
  EXPECT_DOUBLE_EQ(total_area(g, tris), 4.0);
  const std::set<Edge> pieces = constraint_pieces(g);
  EXPECT_TRUE(pieces.count(undirected(0, mid)) && pieces.count(undirected(mid, 2)));
  EXPECT_TRUE(pieces.count(undirected(0, bottom)) && pieces.count(undirected(bottom, 1)));
  expect_valid_cdt(g, tris, pieces, pieces);
  for (std::size_t t = 0; t < tris.size(); t += 3)
    for (int k = 0; k < 3; ++k) {
      const Edge e = undirected(tris[t + k], tris[t + (k + 1) % 3]);
      EXPECT_NE(e, undirected(0, 2));
      EXPECT_NE(e, undirected(0, 1));
    }
  // Every triangle lies on one side of the diagonal (none crosses it).
  for (std::size_t t = 0; t < tris.size(); t += 3) {
    int pos = 0, neg = 0;
    for (int k = 0; k < 3; ++k) {
      const double s = orient2d(at(g, 0), at(g, 2), at(g, tris[t + k]));
      pos += s > 0, neg += s < 0;
    }
    EXPECT_FALSE(pos && neg) << "triangle " << t / 3 << " crosses the diagonal";
  }
}

TEST(Triangulate2d, CrossingConstraintsThrowInfeasibleNamingBoth) {
  Graph2d g;
  add_polygon(g, {{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  add_edge(g, 0, 2);
  add_edge(g, 1, 3);
  try {
    triangulate_2d(g);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Infeasible);
    EXPECT_STREQ(e.what(), "constraint edges 1-3 and 0-2 cross");
  }
}

// The crossing is found on the second piece of a split edge; the message still names the
// input edges.
TEST(Triangulate2d, CrossingAfterSplitNamesInputEdges) {
  Graph2d g;
  add_polygon(g, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  add_vertex(g, 1, 1);  // 4, on 0-2
  const int p = add_vertex(g, 3, 2), q = add_vertex(g, 2, 3);
  add_edge(g, 0, 2);
  add_edge(g, p, q);
  try {
    triangulate_2d(g);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Infeasible);
    EXPECT_STREQ(e.what(), "constraint edges 5-6 and 0-2 cross");
  }
}

TEST(Triangulate2d, TouchingAndOverlappingConstraintsAreFine) {
  Graph2d g;
  add_polygon(g, {{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  const int a = add_vertex(g, 1, 2), b = add_vertex(g, 2, 2), c = add_vertex(g, 3, 2);
  const int up = add_vertex(g, 2, 3);
  add_edge(g, a, c);   // through b
  add_edge(g, b, up);  // T-junction at b
  add_edge(g, a, b);   // overlaps a-c
  add_edge(g, c, a);   // duplicate, reversed
  const std::vector<int> tris = triangulate_2d(g);
  EXPECT_DOUBLE_EQ(total_area(g, tris), 16.0);
  expect_valid_cdt(g, tris);
}

TEST(Triangulate2d, Grid30CocircularEverywhere) {
  Graph2d g;
  const int m = 30;
  for (int j = 0; j < m; ++j)
    for (int i = 0; i < m; ++i) add_vertex(g, i, j);
  std::vector<int> loop;
  for (int i = 0; i < m; ++i) loop.push_back(i);
  for (int j = 1; j < m; ++j) loop.push_back(j * m + m - 1);
  for (int i = m - 2; i >= 0; --i) loop.push_back((m - 1) * m + i);
  for (int j = m - 2; j >= 1; --j) loop.push_back(j * m);
  add_loop(g, loop);
  const std::vector<int> tris = triangulate_2d(g);
  EXPECT_EQ(tris.size(), 3u * 2 * (m - 1) * (m - 1));
  EXPECT_DOUBLE_EQ(total_area(g, tris), (m - 1.0) * (m - 1.0));
  expect_valid_cdt(g, tris);
}

// Long segments between grid points, each through several grid vertices and many cocircular
// quadruples: the pseudo-polygons are full of ties.
TEST(Triangulate2d, GridWithRandomNonCrossingSegments) {
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    Graph2d g;
    const int m = 16;
    for (int j = 0; j < m; ++j)
      for (int i = 0; i < m; ++i) add_vertex(g, i, j);
    add_loop(g, {0, m - 1, m * m - 1, m * (m - 1)});  // the sides, split at every vertex
    std::mt19937 gen(seed);
    std::vector<Edge> accepted;
    auto crosses = [&](int a, int b, int c, int d) {
      const double o1 = orient2d(at(g, a), at(g, b), at(g, c));
      const double o2 = orient2d(at(g, a), at(g, b), at(g, d));
      const double o3 = orient2d(at(g, c), at(g, d), at(g, a));
      const double o4 = orient2d(at(g, c), at(g, d), at(g, b));
      return o1 * o2 < 0 && o3 * o4 < 0;
    };
    for (int tries = 0; tries < 400 && accepted.size() < 40; ++tries) {
      const int a = static_cast<int>(gen() % (m * m)), b = static_cast<int>(gen() % (m * m));
      if (a == b) continue;
      bool ok = true;
      for (const auto& [c, d] : accepted) ok = ok && !crosses(a, b, c, d);
      if (ok) accepted.emplace_back(a, b);
    }
    for (const auto& [a, b] : accepted) add_edge(g, a, b);
    const std::vector<int> tris = triangulate_2d(g);
    EXPECT_EQ(tris.size(), 3u * 2 * (m - 1) * (m - 1)) << "seed " << seed;
    EXPECT_DOUBLE_EQ(total_area(g, tris), (m - 1.0) * (m - 1.0));
    expect_valid_cdt(g, tris);
  }
}

// Coordinates from a fixed 64-bit generator (portable, unlike the std distributions).
double uniform(std::mt19937_64& gen) { return static_cast<double>(gen() >> 11) * 0x1p-53; }

TEST(Triangulate2d, RandomStarPolygonsByProperties) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 gen(seed);
    Graph2d g;
    std::vector<int> loop;
    const int corners = 200;
    for (int k = 0; k < corners; ++k) {
      const double angle = 2 * M_PI * k / corners, radius = 0.2 + uniform(gen);
      loop.push_back(add_vertex(g, radius * std::cos(angle), radius * std::sin(angle)));
    }
    add_loop(g, loop);
    for (int k = 0; k < 50; ++k) add_vertex(g, 0.4 * uniform(gen) - 0.2, 0.4 * uniform(gen) - 0.2);
    const std::vector<int> tris = triangulate_2d(g);
    const double area = shoelace(g, loop);
    EXPECT_NEAR(total_area(g, tris), area, 1e-12 * area) << "seed " << seed;
    for (const auto& [x, y] : centroids(g, tris))
      EXPECT_TRUE(inside_loop(g, loop, x, y)) << "seed " << seed << " " << x << " " << y;
    expect_valid_cdt(g, tris);
  }
}

TEST(Triangulate2d, RandomStarWithStarHoleAndHolePoint) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    std::mt19937_64 gen(seed);
    Graph2d g;
    std::vector<int> outer, inner;
    for (int k = 0; k < 120; ++k) {
      const double angle = 2 * M_PI * k / 120;
      const double r_out = 2 + uniform(gen), r_in = 0.5 + 0.5 * uniform(gen);
      outer.push_back(add_vertex(g, r_out * std::cos(angle), r_out * std::sin(angle)));
      inner.push_back(add_vertex(g, r_in * std::cos(angle + 0.01), r_in * std::sin(angle + 0.01)));
    }
    add_loop(g, outer);
    add_loop(g, inner);
    for (int k = 0; k < 100; ++k) {
      const double angle = 2 * M_PI * uniform(gen), r = 1.05 + 0.9 * uniform(gen);
      add_vertex(g, r * std::cos(angle), r * std::sin(angle));
    }
    g.holes = {0, 0, 50, 50};  // the second is outside the hull: ignored
    const std::vector<int> tris = triangulate_2d(g);
    const double area = shoelace(g, outer) - shoelace(g, inner);
    EXPECT_NEAR(total_area(g, tris), area, 1e-12 * area) << "seed " << seed;
    for (const auto& [x, y] : centroids(g, tris))
      EXPECT_TRUE(inside_loop(g, outer, x, y) && !inside_loop(g, inner, x, y)) << "seed " << seed;
    expect_valid_cdt(g, tris);
  }
}

TEST(Triangulate2d, HoleOnConstraintEdgeTakesTheLeftSideOfLowToHigh) {
  Graph2d g;
  add_polygon(g, {{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  const int bottom = add_vertex(g, 1, 0), top = add_vertex(g, 1, 2);
  add_edge(g, top, bottom);  // direction does not matter: 4 -> 5 points up, left is x < 1
  g.holes = {1, 1};
  const std::vector<int> tris = triangulate_2d(g);
  EXPECT_DOUBLE_EQ(total_area(g, tris), 2.0);
  for (const auto& [x, y] : centroids(g, tris)) EXPECT_GT(x, 1);
}

TEST(Triangulate2d, HoleOnVertexOrOutsideIsIgnored) {
  Graph2d g;
  add_polygon(g, {{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  add_vertex(g, 1, 1);
  g.holes = {1, 1, -5, 0.5, 2, 1};  // on a vertex, outside, on a hull edge (the only side)
  const std::vector<int> tris = triangulate_2d(g);
  EXPECT_TRUE(tris.empty());  // the hull-edge hole eats everything: no inner constraints
  g.holes = {1, 1, -5, 0.5};
  EXPECT_DOUBLE_EQ(total_area(g, triangulate_2d(g)), 4.0);
}

TEST(Triangulate2d, CollinearOrTooFewVerticesGiveNothing) {
  Graph2d g;
  EXPECT_TRUE(triangulate_2d(g).empty());
  add_vertex(g, 0, 0);
  add_vertex(g, 1, 1);
  EXPECT_TRUE(triangulate_2d(g).empty());
  add_vertex(g, 3, 3);
  add_vertex(g, 2, 2);
  add_edge(g, 0, 2);
  EXPECT_TRUE(triangulate_2d(g).empty());
}

TEST(Triangulate2d, MalformedInputThrowsInputErrors) {
  const auto kind_of = [](const Graph2d& g) {
    try {
      triangulate_2d(g);
    } catch (const Error& e) {
      return std::make_pair(e.kind(), std::string(e.what()));
    }
    return std::make_pair(ErrorKind::Internal, std::string("no error"));
  };
  Graph2d g;
  add_polygon(g, {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  Graph2d dup = g;
  add_vertex(dup, 1, 0);
  EXPECT_EQ(kind_of(dup),
            std::make_pair(ErrorKind::Input, std::string("vertices 1 and 4 coincide")));
  Graph2d bad_index = g;
  add_edge(bad_index, 0, 9);
  EXPECT_EQ(kind_of(bad_index).first, ErrorKind::Input);
  EXPECT_NE(kind_of(bad_index).second.find("refers to vertex 9"), std::string::npos);
  Graph2d loop_edge = g;
  add_edge(loop_edge, 2, 2);
  EXPECT_EQ(kind_of(loop_edge).first, ErrorKind::Input);
  Graph2d odd = g;
  odd.holes = {0.5};
  EXPECT_EQ(kind_of(odd).first, ErrorKind::Input);
  Graph2d nan = g;
  nan.xy[3] = std::nan("");
  EXPECT_EQ(kind_of(nan).first, ErrorKind::Input);
}

// The store's own self-check after each phase, on random points and a grid (ties everywhere).
TEST(Triangulate2d, StoreInvariantsHoldAfterEachPhase) {
  for (int grid = 0; grid < 2; ++grid) {
    Graph2d g;
    std::mt19937_64 gen(7);
    if (grid) {
      for (int j = 0; j < 12; ++j)
        for (int i = 0; i < 12; ++i) add_vertex(g, i, j);
      add_edge(g, 0, 143);   // the diagonal, through every (k, k)
      add_edge(g, 1, 131);   // y = x - 1
      add_edge(g, 24, 141);  // y = x + 2
      add_edge(g, 72, 83);   // y = 6, through vertices of the three above
    } else {
      for (int k = 0; k < 10; ++k) {  // short random edges first; a crossing ends the test
        const double x = uniform(gen), y = uniform(gen);
        add_vertex(g, x, y);
        add_vertex(g, x + 0.05 * uniform(gen), y + 0.05 * uniform(gen));
        add_edge(g, 2 * k, 2 * k + 1);
      }
      for (int k = 0; k < 2000; ++k) add_vertex(g, uniform(gen), uniform(gen));
    }
    std::vector<std::uint32_t> order(g.xy.size() / 2);
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::uint32_t>(i);
    cdt2d::TriMesh2d mesh(g.xy.data(), static_cast<int>(order.size()));
    ASSERT_TRUE(cdt2d::build_delaunay_2d(mesh, order));
    EXPECT_EQ(mesh.check(), "");
    cdt2d::ConstraintInserter inserter(mesh, g.edges);
    try {
      for (std::size_t e = 0; 2 * e < g.edges.size(); ++e) {
        inserter.insert(static_cast<int>(e));
        ASSERT_EQ(mesh.check(), "") << "after edge " << e;
      }
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Infeasible) << e.what();
    }
  }
}

TEST(Triangulate2d, HundredThousandPointsInCirclePolygon) {
  std::mt19937_64 gen(42);
  Graph2d g;
  std::vector<int> loop;
  const int boundary = 2000, interior = 100000;
  for (int k = 0; k < boundary; ++k) {
    const double angle = 2 * M_PI * k / boundary;
    loop.push_back(add_vertex(g, std::cos(angle), std::sin(angle)));
  }
  add_loop(g, loop);
  while (static_cast<int>(g.xy.size() / 2) < boundary + interior) {
    const double x = 2 * uniform(gen) - 1, y = 2 * uniform(gen) - 1;
    if (x * x + y * y < 0.98) add_vertex(g, x, y);
  }
  const std::vector<int> tris = triangulate_2d(g);
  EXPECT_EQ(tris.size(), 3u * (boundary + 2 * interior - 2));
  const double area = shoelace(g, loop);
  EXPECT_NEAR(total_area(g, tris), area, 1e-12 * area);
  std::set<Edge> sides;
  for (std::size_t i = 0; i < loop.size(); ++i)
    sides.insert(undirected(loop[i], loop[(i + 1) % loop.size()]));
  expect_valid_cdt(g, tris, sides, sides);  // no vertex lies on a side: they are the pieces
}

// The lone-triangle shortcut (a facet that is one triangle) must answer as the full path:
// counterclockwise whatever the input order, empty when an edge is missing or the corners
// are collinear.
TEST(Triangulate2d, LoneTriangleShortcut) {
  Graph2d cw;
  cw.xy = {0, 0, 0, 1, 1, 0};  // clockwise
  cw.edges = {0, 1, 1, 2, 2, 0};
  EXPECT_EQ(triangulate_2d(cw), (std::vector<int>{0, 2, 1}));
  Graph2d two_edges = cw;
  two_edges.edges = {0, 1, 1, 2, 0, 1};  // a repeated edge, 2-0 missing: nothing enclosed
  EXPECT_TRUE(triangulate_2d(two_edges).empty());
  Graph2d flat;
  flat.xy = {0, 0, 1, 1, 2, 2};
  flat.edges = {0, 1, 1, 2, 2, 0};
  EXPECT_TRUE(triangulate_2d(flat).empty());
}

}  // namespace
}  // namespace tetmesh::plc
