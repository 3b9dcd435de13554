#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "plc/nearly_planar.h"
#include "plc/plc.h"
#include "tetmesh/error.h"

namespace tetmesh::plc {
namespace {

// The unit cube as a .poly file would give it, numbered from 1 (indices stored 0-based).
MeshData cube() {
  MeshData m;
  m.first_number = 1;
  for (int i = 0; i < 8; ++i)
    m.points.insert(m.points.end(), {double(i & 1), double((i >> 1) & 1), double(i >> 2)});
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) m.facets.push_back(Facet{{{f[0], f[1], f[2], f[3]}}, {}});
  m.facet_markers = {1, 2, 3, 4, 5, 6};
  return m;
}

// One facet (numbered 1) of the given polygons over the given points.
MeshData one_facet(std::vector<double> points, std::vector<std::vector<int>> polygons) {
  MeshData m;
  m.first_number = 1;
  m.points = std::move(points);
  m.facets.push_back(Facet{std::move(polygons), {}});
  return m;
}

const std::vector<double> kSquare = {0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0};

// The message of the Error{Input} that build_plc throws, or "" when it does not throw.
std::string refusal(const MeshData& m, double tolerance = 1e-8) {
  Options options;
  options.tolerance = tolerance;
  try {
    build_plc(m, options);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input) << e.what();
    return e.what();
  }
  return "";
}

Plc build(const MeshData& m, double tolerance = 1e-8) {
  Options options;
  options.tolerance = tolerance;
  return build_plc(m, options);
}

bool has_segment(const Plc& plc, int a, int b) {
  return std::any_of(plc.segments.begin(), plc.segments.end(), [&](const Segment& s) {
    return s.a == std::min(a, b) && s.b == std::max(a, b);
  });
}

TEST(BuildPlc, CubeIsValidWithTwelveSegments) {
  Plc plc = build(cube());
  EXPECT_EQ(plc.num_vertices(), 8u);
  EXPECT_EQ(plc.duplicate_points, 0u);
  EXPECT_EQ(plc.first_number, 1);
  ASSERT_EQ(plc.facets.size(), 6u);
  ASSERT_EQ(plc.segments.size(), 12u);
  for (std::size_t i = 0; i < plc.segments.size(); ++i) {
    const Segment& s = plc.segments[i];
    EXPECT_LT(s.a, s.b);
    if (i > 0) {
      const Segment& r = plc.segments[i - 1];
      EXPECT_TRUE(r.a < s.a || (r.a == s.a && r.b < s.b));
    }
    EXPECT_EQ(s.facets.size(), 2u);  // every cube edge bounds two faces
  }
  for (int f = 0; f < 6; ++f) {
    EXPECT_EQ(plc.facets[f].marker, f + 1);
    EXPECT_EQ(plc.facets[f].input_facet, f);
    EXPECT_EQ(plc.facets[f].polygons, cube().facets[f].polygons);
  }
  // Faces 0 and 1 lie in z = const, faces 2-3 in y = const, faces 4-5 in x = const.
  const int axis[6] = {2, 2, 1, 1, 0, 0};
  for (int f = 0; f < 6; ++f) {
    EXPECT_EQ(plc.facets[f].drop_axis, axis[f]);
    const auto& t = plc.facets[f].plane;
    EXPECT_TRUE(t[0] != t[1] && t[1] != t[2] && t[0] != t[2]);
    for (int v : t) {
      const auto& poly = plc.facets[f].polygons[0];
      EXPECT_NE(std::find(poly.begin(), poly.end(), v), poly.end());
    }
  }
}

TEST(BuildPlc, ExactDuplicatesAreMerged) {
  MeshData m = cube();
  m.points.insert(m.points.end(), {0, 0, 0});     // point 9 = point 1
  m.points.insert(m.points.end(), {-0.0, 1, 1});  // point 10 = point 7 (0, 1, 1)
  m.facets[2].polygons[0][0] = 8;                 // face 3 uses the copy of point 1
  m.facets[3].polygons[0][1] = 9;
  Plc plc = build(m);
  EXPECT_EQ(plc.num_vertices(), 8u);
  EXPECT_EQ(plc.duplicate_points, 2u);
  ASSERT_EQ(plc.vertex_of_input.size(), 10u);
  EXPECT_EQ(plc.vertex_of_input[8], plc.vertex_of_input[0]);
  EXPECT_EQ(plc.vertex_of_input[9], plc.vertex_of_input[6]);
  EXPECT_EQ(plc.input_of_vertex[plc.vertex_of_input[8]], 0);
  EXPECT_EQ(plc.facets[2].polygons[0][0], plc.vertex_of_input[0]);
  EXPECT_EQ(plc.segments.size(), 12u);
}

TEST(BuildPlc, HolesRegionsAndFacetHolesAreCopied) {
  MeshData m = cube();
  m.holes = {5, 5, 5};
  m.regions = {0.5, 0.5, 0.5, 7, 0.1};
  m.facets[0].holes = {0.5, 0.5, 0};
  Plc plc = build(m);
  EXPECT_EQ(plc.holes, m.holes);
  EXPECT_EQ(plc.regions, m.regions);
  EXPECT_EQ(plc.facets[0].holes, m.facets[0].holes);
}

TEST(BuildPlc, IndexOutOfRangeIsRefused) {
  MeshData m = cube();
  m.facets[1].polygons[0][2] = 98;
  EXPECT_EQ(refusal(m), "facet 2 polygon 1 refers to point 99; only 8 points exist");
  m.facets[1].polygons[0][2] = -1;
  EXPECT_EQ(refusal(m), "facet 2 polygon 1 refers to point 0; only 8 points exist");
}

TEST(BuildPlc, FacetWithoutPolygonsIsRefused) {
  MeshData m = cube();
  m.facets[4].polygons.clear();
  EXPECT_EQ(refusal(m), "facet 5 has no polygons");
}

TEST(BuildPlc, NonFiniteCoordinateIsRefused) {
  MeshData m = cube();
  m.points[3 * 2 + 1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refusal(m), "point 3 has a non-finite coordinate");
}

TEST(BuildPlc, RepeatedCornerIsRefused) {
  MeshData m = one_facet(kSquare, {{0, 1, 2, 1, 3}});
  EXPECT_EQ(refusal(m), "facet 1 polygon 1: corner 2 repeats");
}

TEST(BuildPlc, EdgeOfMergedEndsHasZeroLength) {
  std::vector<double> points = kSquare;
  points.insert(points.end(), {2, 0, 0});  // point 5 = point 2
  MeshData m = one_facet(points, {{0, 1, 4, 2, 3}});
  EXPECT_EQ(refusal(m), "facet 1 polygon 1: edge 2-5 has zero length");
  MeshData segment = one_facet(points, {{0, 1, 2, 3}, {1, 4}});
  EXPECT_EQ(refusal(segment), "facet 1 polygon 2: edge 2-5 has zero length");
}

TEST(BuildPlc, MergedCornersApartTouch) {
  std::vector<double> points = kSquare;
  points.insert(points.end(), {1, 1, 0, 1, 1, 0});  // points 5 and 6 coincide
  MeshData m = one_facet(points, {{0, 4, 1, 2, 5, 3}});
  EXPECT_EQ(refusal(m), "facet 1 polygon 1 touches itself: corners 5 and 6 are the same point");
}

TEST(BuildPlc, CollinearPolygonHasZeroArea) {
  MeshData m = one_facet({0, 0, 0, 1, 1, 1, 3, 3, 3, 2, 2, 2}, {{0, 1, 2, 3}});
  EXPECT_EQ(refusal(m), "facet 1 polygon 1 has zero area");
  MeshData triangle = one_facet({0, 0, 0, 1, 1, 1, 3, 3, 3}, {{0, 2, 1}});
  EXPECT_EQ(refusal(triangle), "facet 1 polygon 1 has zero area");
}

TEST(BuildPlc, FacetOfCollinearSegmentsSpansNoPlane) {
  MeshData m = one_facet({0, 0, 0, 1, 1, 1, 3, 3, 3}, {{0, 1}, {1, 2}});
  EXPECT_EQ(refusal(m), "facet 1 spans no plane: its points are collinear");
}

TEST(BuildPlc, BowtieCrossesItself) {
  MeshData m = one_facet(kSquare, {{0, 1, 3, 2}});
  EXPECT_EQ(refusal(m), "facet 1 polygon 1 crosses itself: edges 2-4 and 3-1 cross");
}

TEST(BuildPlc, CornerOnANonAdjacentEdgeTouches) {
  // Corner 5 (1, 0, 0) lies on edge 1-2 of the same polygon.
  std::vector<double> points = kSquare;
  points.insert(points.end(), {1, 0, 0, 1, 1, 0});
  MeshData m = one_facet(points, {{0, 1, 2, 5, 4, 3}});
  EXPECT_EQ(refusal(m), "facet 1 polygon 1 touches itself: corner 5 lies on edge 1-2");
}

TEST(BuildPlc, NeighbouringEdgesFoldingBackTouch) {
  // Edge 2-5 runs back along edge 1-2: corner 5 lies inside it.
  std::vector<double> points = kSquare;
  points.insert(points.end(), {1, 0, 0});
  MeshData m = one_facet(points, {{0, 1, 4, 2, 3}});
  EXPECT_EQ(refusal(m), "facet 1 polygon 1 touches itself: corner 5 lies on edge 1-2");
}

TEST(BuildPlc, SelfTouchIsSeenInAFacetOfAnotherPlane) {
  // The bowtie in the plane x = y (projection drops x or y): the test is done in the plane.
  MeshData m = one_facet({0, 0, 0, 2, 2, 0, 2, 2, 2, 0, 0, 2}, {{0, 1, 3, 2}});
  EXPECT_EQ(refusal(m), "facet 1 polygon 1 crosses itself: edges 2-4 and 3-1 cross");
}

// A 40-corner convex polygon in z = 0 (more corners than the all-pairs check takes).
MeshData many_cornered(bool swap_two) {
  std::vector<double> points;
  std::vector<int> polygon;
  for (int i = 0; i < 40; ++i) {
    points.insert(points.end(), {std::cos(i * 0.05 * M_PI), std::sin(i * 0.05 * M_PI), 0});
    polygon.push_back(i);
  }
  if (swap_two) std::swap(polygon[10], polygon[11]);
  return one_facet(points, {polygon});
}

TEST(BuildPlc, ManyCorneredPolygonCrossingItselfIsFound) {
  EXPECT_EQ(refusal(many_cornered(false)), "");
  EXPECT_EQ(refusal(many_cornered(true)),
            "facet 1 polygon 1 crosses itself: edges 10-12 and 11-13 cross");
}

TEST(BuildPlc, FacetBeyondToleranceIsNotPlanar) {
  MeshData m = one_facet({0, 0, 0, 2, 0, 0, 2, 2, 0.01, 0, 2, 0}, {{0, 1, 2, 3}});
  // The plane is of point 1, the one farthest from it (3) and the first best third (2); point
  // 4 is off it by v / l^3 with v = 0.04 / 6 and l the tetrahedron's average edge length.
  double l = (2 + 2 + 2 * std::sqrt(4 + 1e-4) + std::sqrt(8 + 1e-4) + std::sqrt(8.0)) / 6;
  double ratio = 0.04 / 6 / (l * l * l);
  ASSERT_GT(ratio, 5.65e-4);
  ASSERT_LT(ratio, 5.75e-4);
  EXPECT_EQ(refusal(m),
            "facet 1 is not planar: point 4 is off the plane of points 1 3 2 "
            "(relative distance 5.7e-4 > tolerance 1e-8)");
  EXPECT_EQ(refusal(m, 1e-3), "");  // planar within a looser -T
}

TEST(BuildPlc, ZeroToleranceRefusesAnyDeviation) {
  MeshData m = one_facet({0, 0, 0, 2, 0, 0, 2, 2, 1e-300, 0, 2, 0}, {{0, 1, 2, 3}});
  EXPECT_EQ(refusal(m, 0).rfind("facet 1 is not planar: point 4 is off the plane", 0), 0u);
}

TEST(BuildPlc, NearlyPlanarFacetBecomesItsTriangles) {
  MeshData m = one_facet({0, 0, 0, 2, 0, 0, 2, 2, 1e-12, 0, 2, 0}, {{0, 1, 2, 3}});
  m.facet_markers = {7};
  Plc plc = build(m);
  ASSERT_EQ(plc.facets.size(), 2u);
  for (const PlcFacet& f : plc.facets) {
    EXPECT_EQ(f.marker, 7);
    EXPECT_EQ(f.input_facet, 0);
    ASSERT_EQ(f.polygons.size(), 1u);
    ASSERT_EQ(f.polygons[0].size(), 3u);
    std::array<int, 3> corners{f.polygons[0][0], f.polygons[0][1], f.polygons[0][2]};
    EXPECT_EQ(f.plane, corners);
  }
  EXPECT_EQ(plc.segments.size(), 5u);  // four sides and the diagonal
  const Segment* diagonal = nullptr;
  for (const Segment& s : plc.segments)
    if (s.facets.size() == 2) diagonal = &s;
  ASSERT_NE(diagonal, nullptr);
  EXPECT_TRUE((diagonal->a == 0 && diagonal->b == 2) || (diagonal->a == 1 && diagonal->b == 3));
}

TEST(BuildPlc, NearlyPlanarLShapeIsCutIntoItsTriangles) {
  // A non-convex hexagon (an L) in z = 0 with one corner raised 1e-13: the cut must not go
  // across the notch. The triangles' projected areas add up to the L's area, 3.
  MeshData m =
      one_facet({0, 0, 0, 2, 0, 0, 2, 1, 0, 1, 1, 1e-13, 1, 2, 0, 0, 2, 0}, {{0, 1, 2, 3, 4, 5}});
  Plc plc = build(m);
  ASSERT_EQ(plc.facets.size(), 4u);
  double area = 0;
  for (const PlcFacet& f : plc.facets) {
    const auto& t = f.polygons[0];
    const double *a = plc.point(t[0]), *b = plc.point(t[1]), *c = plc.point(t[2]);
    area += std::fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
    EXPECT_EQ(f.drop_axis, 2);
  }
  EXPECT_DOUBLE_EQ(area, 3.0);
  EXPECT_EQ(plc.segments.size(), 9u);  // six sides and three diagonals
}

TEST(BuildPlc, NearlyPlanarFacetIsNotCutIntoNeedles) {
  // A pentagon whose corner 3 turns by only 1e-3 rad (corner 2 raised 1e-12, so the facet is
  // planar only within -T). An ear at corner 3 would be the needle 2-3-4, its long edge 2-4 a
  // constraint 1e-3 from corner 3; the constrained Delaunay cut joins 3 to the far corners.
  MeshData m = one_facet({0, 0, 0, 4, 0, 0, 4, 4, 1e-12, 2, 4.002, 0, 0, 4, 0}, {{0, 1, 2, 3, 4}});
  Plc plc = build(m);
  ASSERT_EQ(plc.facets.size(), 3u);
  for (const Segment& s : plc.segments)
    EXPECT_FALSE((s.a == 2 && s.b == 4) || (s.a == 4 && s.b == 2)) << "needle edge 2-4";
}

// The facets' triangles projected to z = 0: their total area, and whether any has `v` as a
// corner (every facet must be a triangle, every triangle from input facet 1 with marker 7).
struct Pieces {
  double area = 0;
  std::size_t count = 0;
};
Pieces triangles_of(const Plc& plc) {
  Pieces p;
  for (const PlcFacet& f : plc.facets) {
    EXPECT_EQ(f.marker, 7);
    EXPECT_EQ(f.input_facet, 0);
    EXPECT_EQ(f.polygons.size(), 1u);
    EXPECT_EQ(f.polygons[0].size(), 3u);
    if (f.polygons.size() != 1 || f.polygons[0].size() != 3) continue;
    const auto& t = f.polygons[0];
    const double *a = plc.point(t[0]), *b = plc.point(t[1]), *c = plc.point(t[2]);
    p.area += std::fabs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2;
    ++p.count;
  }
  return p;
}

bool is_corner(const Plc& plc, int v) {
  for (const PlcFacet& f : plc.facets)
    for (const auto& polygon : f.polygons)
      if (std::find(polygon.begin(), polygon.end(), v) != polygon.end()) return true;
  return false;
}

// A 4 x 4 square in z = 0 with corner 3 raised 1e-12 (planar within -T 1e-8, not exactly),
// marker 7; more points and polygons are added by the tests.
MeshData nearly_planar_square(std::vector<double> more_points,
                              std::vector<std::vector<int>> more_polygons) {
  std::vector<double> points = {0, 0, 0, 4, 0, 0, 4, 4, 1e-12, 0, 4, 0};
  points.insert(points.end(), more_points.begin(), more_points.end());
  std::vector<std::vector<int>> polygons = {{0, 1, 2, 3}};
  polygons.insert(polygons.end(), more_polygons.begin(), more_polygons.end());
  MeshData m = one_facet(points, polygons);
  m.facet_markers = {7};
  return m;
}

TEST(BuildPlc, NearlyPlanarFacetWithAHoleIsTriangulatedTogether) {
  // The inner square 5-8 with a hole point: the triangles cover the ring between them.
  MeshData m = nearly_planar_square({1, 1, 0, 3, 1, 0, 3, 3, 0, 1, 3, 0}, {{4, 5, 6, 7}});
  m.facets[0].holes = {2, 2, 0};
  Plc plc = build(m);
  const Pieces p = triangles_of(plc);
  EXPECT_EQ(p.count, plc.facets.size());
  EXPECT_DOUBLE_EQ(p.area, 12.0);
  for (const PlcFacet& f : plc.facets) {
    double c[2] = {0, 0};
    for (int v : f.polygons[0])
      for (int k = 0; k < 2; ++k) c[k] += plc.point(v)[k] / 3;
    EXPECT_FALSE(c[0] > 1 && c[0] < 3 && c[1] > 1 && c[1] < 3) << "a triangle in the hole";
  }
  // Every edge of both squares is a segment of one triangle (the facet's boundary).
  const int sides[8][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}};
  for (const auto& e : sides) {
    ASSERT_TRUE(has_segment(plc, e[0], e[1])) << e[0] << "-" << e[1];
    for (const Segment& s : plc.segments)
      if (s.a == std::min(e[0], e[1]) && s.b == std::max(e[0], e[1])) {
        EXPECT_EQ(s.facets.size(), 1u);
      }
  }
}

TEST(BuildPlc, NearlyPlanarFacetKeepsItsSegmentsAndPoints) {
  // A 2-corner polygon from corner 2 to corner 4 (a diagonal) and an isolated point 5 inside.
  MeshData m = nearly_planar_square({3, 3, 0}, {{1, 3}, {4}});
  Plc plc = build(m);
  const Pieces p = triangles_of(plc);
  EXPECT_EQ(p.count, plc.facets.size());
  EXPECT_DOUBLE_EQ(p.area, 16.0);
  EXPECT_TRUE(is_corner(plc, 4));
  ASSERT_TRUE(has_segment(plc, 1, 3));
  for (const Segment& s : plc.segments)
    if (s.a == 1 && s.b == 3) {
      EXPECT_EQ(s.facets.size(), 2u);  // triangles on both sides
    }
}

TEST(BuildPlc, NearlyPlanarFacetPointOutsideItsPolygonsIsLeftLoose) {
  MeshData m = nearly_planar_square({5, 1, 0}, {{4}});
  Plc plc = build(m);
  EXPECT_DOUBLE_EQ(triangles_of(plc).area, 16.0);
  EXPECT_FALSE(is_corner(plc, 4));
  EXPECT_EQ(plc.num_vertices(), 5u);  // still a vertex of the PLC
}

TEST(BuildPlc, NearlyPlanarFacetBeyondToleranceIsStillRefused) {
  MeshData m = nearly_planar_square({1, 1, 0, 3, 1, 0, 3, 3, 0, 1, 3, 0}, {{4, 5, 6, 7}});
  m.points[3 * 2 + 2] = 0.01;  // corner 3 raised 0.01: inner corner 7 is the farthest off
  EXPECT_EQ(refusal(m).rfind("facet 1 is not planar: point 7 is off the plane of points 1 3 2 (", 0),
            0u)
      << refusal(m);
}

// What follows "cannot be cut into triangles: " in a refusal ("" when it is not one).
std::string why_not_cut(const std::string& refusal) {
  const std::string lead = " and cannot be cut into triangles: ";
  const std::size_t at = refusal.find(lead);
  return at == std::string::npos ? "" : refusal.substr(at + lead.size());
}

TEST(BuildPlc, NearlyPlanarFacetPointOnAnEdgeOnlyInProjectionIsRefused) {
  // Point 5 projects onto edge 2-3 (x = 4) but lies below that edge, which rises to z = 1e-12.
  MeshData m = nearly_planar_square({4, 2, 1e-13}, {{4}});
  EXPECT_EQ(refusal(m),
            "facet 1 is only nearly planar (point 4 off by 2.8e-14 <= tolerance 1e-8) and "
            "cannot be cut into triangles: point 5 lies on its edge 2-3 in its projection but "
            "not in space; make it exactly planar");
  m.points[3 * 4 + 2] = 5e-13;  // on the edge in space too: the edge is split there
  Plc plc = build(m);
  EXPECT_TRUE(has_segment(plc, 1, 4));
  EXPECT_TRUE(has_segment(plc, 4, 2));
  EXPECT_FALSE(has_segment(plc, 1, 2));
  EXPECT_DOUBLE_EQ(triangles_of(plc).area, 16.0);
}

TEST(BuildPlc, NearlyPlanarFacetWithCrossingPolygonsIsRefused) {
  // Segment 5-6 crosses edge 1-2 of the square.
  MeshData m = nearly_planar_square({2, -1, 0, 2, 1, 0}, {{4, 5}});
  EXPECT_EQ(why_not_cut(refusal(m)),
            "its polygons cross or touch each other in its projection; make it exactly planar");
  // A segment outside the square is on no triangle.
  MeshData outside = nearly_planar_square({5, 1, 0, 5, 2, 0}, {{4, 5}});
  EXPECT_EQ(why_not_cut(refusal(outside)),
            "its edge 5-6 is outside its polygons or in a hole, so no triangle has it; make it "
            "exactly planar");
}

TEST(BuildPlc, NearlyPlanarFacetHoleTakingEverythingIsRefused) {
  // The hole point empties the whole square, or with a diagonal the triangle below it (whose
  // two sides then bound nothing).
  MeshData m = nearly_planar_square({}, {});
  m.facets[0].holes = {3, 1, 0};
  EXPECT_EQ(why_not_cut(refusal(m)), "no triangle is left; make it exactly planar");
  m.facets[0].polygons.push_back({0, 2});
  EXPECT_EQ(why_not_cut(refusal(m)),
            "its edge 1-2 is outside its polygons or in a hole, so no triangle has it; make it "
            "exactly planar");
}

TEST(BuildPlc, CutFacetsReplaceTheInputFacetForVerification) {
  // Facet 1 (the nearly planar square with a point) and an exactly planar triangle, facet 2.
  MeshData m = nearly_planar_square({3, 3, 0, 0, 0, 5}, {{4}});
  m.facets.push_back(Facet{{{0, 1, 5}}, {}});
  m.facet_markers = {7, 8};
  EXPECT_TRUE(cut_facets(build(cube())).empty());
  const Plc plc = build(m);
  EXPECT_EQ(cut_facets(plc), std::vector<int>{0});
  const MeshData cut = with_cut_facets(m, plc);
  const std::size_t triangles = plc.facets.size() - 1;
  ASSERT_GE(triangles, 4u);  // the point splits the square into at least four
  ASSERT_EQ(cut.facets.size(), 1 + triangles);
  ASSERT_EQ(cut.facet_markers.size(), cut.facets.size());
  EXPECT_EQ(cut.facets[1].polygons, m.facets[1].polygons);  // facet 2 unchanged, in place
  EXPECT_EQ(cut.facet_markers[1], 8);
  bool uses_point = false;
  for (std::size_t f = 0; f < cut.facets.size(); ++f) {
    if (f == 1) continue;
    ASSERT_EQ(cut.facets[f].polygons.size(), 1u);
    EXPECT_EQ(cut.facets[f].polygons[0].size(), 3u);
    EXPECT_EQ(cut.facet_markers[f], 7);
    for (int v : cut.facets[f].polygons[0]) uses_point = uses_point || v == 4;
  }
  EXPECT_TRUE(uses_point);
}

TEST(BuildPlc, VertexInsideAnotherFacetsEdgeSplitsIt) {
  // A square facet in z = 0 and a triangle in x = 1 standing on the square's edge 1-2 at (1,0,0).
  MeshData m =
      one_facet({0, 0, 0, 2, 0, 0, 2, 2, 0, 0, 2, 0, 1, 0, 0, 1, 0, 1, 1, 1, 1}, {{0, 1, 2, 3}});
  m.facets.push_back(Facet{{{4, 5, 6}}, {}});
  Plc plc = build(m);
  ASSERT_EQ(plc.facets.size(), 2u);
  EXPECT_EQ(plc.facets[0].polygons[0], (std::vector<int>{0, 4, 1, 2, 3}));
  EXPECT_FALSE(has_segment(plc, 0, 1));
  EXPECT_TRUE(has_segment(plc, 0, 4));
  EXPECT_TRUE(has_segment(plc, 4, 1));
  EXPECT_EQ(plc.segments.size(), 8u);
}

TEST(BuildPlc, VerticesInsideAnEdgeSplitItInOrder) {
  // Points 5, 6, 7 lie on edge 3-4 (from (2,2,0) to (0,2,0)), listed out of order; the
  // polygon walks the edge from 3 to 4, so they go in as x decreases.
  std::vector<double> points = kSquare;
  points.insert(points.end(), {0.5, 2, 0, 1.5, 2, 0, 1, 2, 0});
  MeshData m = one_facet(points, {{0, 1, 2, 3}, {4}, {5}, {6}});
  Plc plc = build(m);
  EXPECT_EQ(plc.facets[0].polygons[0], (std::vector<int>{0, 1, 2, 5, 6, 4, 3}));
  EXPECT_EQ(plc.segments.size(), 7u);
}

TEST(BuildPlc, SegmentThroughAVertexBecomesAChain) {
  // A 2-corner polygon across the square from (0,0,0) to (2,2,0) through vertex 5 (1,1,0).
  std::vector<double> points = kSquare;
  points.insert(points.end(), {1, 1, 0});
  MeshData m = one_facet(points, {{0, 1, 2, 3}, {0, 2}, {4}});
  Plc plc = build(m);
  const auto& polygons = plc.facets[0].polygons;
  ASSERT_EQ(polygons.size(), 4u);
  EXPECT_EQ(polygons[1], (std::vector<int>{0, 4}));
  EXPECT_EQ(polygons[2], (std::vector<int>{4, 2}));
  EXPECT_EQ(polygons[3], (std::vector<int>{4}));
  EXPECT_FALSE(has_segment(plc, 0, 2));
  EXPECT_EQ(plc.segments.size(), 6u);
}

TEST(BuildPlc, LooseVertexInsideASegmentSplitsIt) {
  // Point 9 belongs to no facet but lies on the cube's edge from point 1 to point 2.
  MeshData m = cube();
  m.points.insert(m.points.end(), {0.25, 0, 0});
  Plc plc = build(m);
  EXPECT_EQ(plc.segments.size(), 13u);
  EXPECT_FALSE(has_segment(plc, 0, 1));
  EXPECT_TRUE(has_segment(plc, 0, 8));
  EXPECT_TRUE(has_segment(plc, 8, 1));
}

TEST(BuildPlc, NearlyCollinearVertexDoesNotSplit) {
  // 1e-17 off the edge from (0,2,0) to (2,2,0)... in doubles 2 + 1e-17 == 2, so use y = 2 -
  // 2^-51, the next double below 2: not on the edge.
  std::vector<double> points = kSquare;
  points.insert(points.end(), {1, std::nextafter(2.0, 0.0), 0});
  MeshData m = one_facet(points, {{0, 1, 2, 3}, {4}});
  Plc plc = build(m);
  EXPECT_EQ(plc.facets[0].polygons[0].size(), 4u);
  EXPECT_EQ(plc.segments.size(), 4u);
}

// A grid of n x n unit squares in z = 0, each a facet: 4n(n+1)... segments 2n(n+1).
TEST(BuildPlc, LargeGridOfQuadsFinishes) {
  const int n = 250;  // 62500 facets
  MeshData m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.points.insert(m.points.end(), {double(i), double(j), 0});
  auto id = [&](int i, int j) { return j * (n + 1) + i; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      m.facets.push_back(Facet{{{id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)}}, {}});
  Plc plc = build(m);
  EXPECT_EQ(plc.facets.size(), std::size_t(n) * n);
  EXPECT_EQ(plc.segments.size(), 2u * n * (n + 1));
}

}  // namespace
}  // namespace tetmesh::plc
