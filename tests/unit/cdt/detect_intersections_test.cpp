#include "cdt/detect_intersections.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "tetmesh/error.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::cdt {
namespace {

// An axis-aligned cube of side `size` at `origin`, appended to m as six quads with markers
// first_marker, first_marker + 1, ...
void add_cube(MeshData& m, double ox, double oy, double oz, double size, int first_marker) {
  const int base = static_cast<int>(m.num_points());
  for (int i = 0; i < 8; ++i)
    m.points.insert(m.points.end(),
                    {ox + size * (i & 1), oy + size * ((i >> 1) & 1), oz + size * (i >> 2)});
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int f = 0; f < 6; ++f) {
    const int* q = quads[f];
    m.facets.push_back(Facet{{{base + q[0], base + q[1], base + q[2], base + q[3]}}, {}});
    m.facet_markers.push_back(first_marker + f);
  }
}

MeshData one_based() {
  MeshData m;
  m.first_number = 1;
  return m;
}

// Two single-triangle facets (markers 7 and 9), the second standing in the plane x = y and
// crossing the first's interior.
MeshData crossing_triangles() {
  MeshData m = one_based();
  m.points = {0, 0, 0, 2, 0, 0, 0, 2, 0, 0.2, 0.2, -1, 0.2, 0.2, 1, 1.5, 1.5, 0.5};
  m.facets.push_back(Facet{{{0, 1, 2}}, {}});
  m.facets.push_back(Facet{{{3, 4, 5}}, {}});
  m.facet_markers = {7, 9};
  return m;
}

struct Detection {
  MeshData out;
  std::vector<std::string> lines;
};

Detection detect(const MeshData& in) {
  Detection r;
  const LogSink log = [&](std::string_view line) { r.lines.emplace_back(line); };
  r.out = detect_intersections(Options{}, in, log);
  return r;
}

std::size_t count_lines(const Detection& r, const std::string& prefix) {
  return static_cast<std::size_t>(std::count_if(r.lines.begin(), r.lines.end(),
                                                [&](auto& l) { return l.rfind(prefix, 0) == 0; }));
}

TEST(DetectIntersections, CleanCubeReportsNothingAndKeepsThePoints) {
  MeshData in = one_based();
  add_cube(in, 0, 0, 0, 1, 1);
  const Detection r = detect(in);
  EXPECT_TRUE(r.out.trifaces.empty());
  EXPECT_TRUE(r.out.tets.empty());
  EXPECT_EQ(r.out.points, in.points);
  EXPECT_EQ(r.out.first_number, 1);
  ASSERT_FALSE(r.lines.empty());
  EXPECT_EQ(r.lines.back(), "No faces are intersecting.");
  EXPECT_EQ(count_lines(r, "  Facet #"), 0u);
}

TEST(DetectIntersections, CrossingTrianglesGiveOnePairInFileNumbering) {
  const Detection r = detect(crossing_triangles());
  ASSERT_EQ(count_lines(r, "  Facet #"), 1u);
  const auto block =
      std::find(r.lines.begin(), r.lines.end(), "  Facet #1 intersects facet #2 at triangles:");
  ASSERT_NE(block, r.lines.end());
  ASSERT_NE(block + 1, r.lines.end());
  // Corners numbered from 1 as in the file, each printed in a field of 4; order within a
  // triangle is the facet triangulation's.
  const std::regex corners(
      R"(    \(   [1-3],    [1-3],    [1-3]\) and \(   [4-6],    [4-6],    [4-6]\))");
  EXPECT_TRUE(std::regex_match(*(block + 1), corners)) << *(block + 1);
  EXPECT_EQ(r.lines.back(), "!! Found 1 pairs of faces are intersecting.");

  ASSERT_EQ(r.out.num_trifaces(), 2u);
  EXPECT_EQ(std::set<int>(r.out.trifaces.begin(), r.out.trifaces.begin() + 3),
            (std::set<int>{0, 1, 2}));  // 0-based in the MeshData
  EXPECT_EQ(std::set<int>(r.out.trifaces.begin() + 3, r.out.trifaces.end()),
            (std::set<int>{3, 4, 5}));
  EXPECT_EQ(r.out.triface_markers, (std::vector<int>{7, 9}));
  EXPECT_EQ(r.out.num_points(), 6u);
}

TEST(DetectIntersections, PairLineEndsWithTheFacetsPlacesWhenKnown) {
  MeshData in = crossing_triangles();
  in.facet_sources.file = "x.poly";
  in.facet_sources.places = {12, 14};
  Detection r = detect(in);
  EXPECT_EQ(count_lines(r, "  Facet #1 intersects facet #2 at triangles: (x.poly:12, x.poly:14)"),
            1u);
  // Binary files give byte offsets; a facet without a place is "?".
  in.facet_sources.bytes = true;
  in.facet_sources.places = {84};
  r = detect(in);
  EXPECT_EQ(count_lines(r, "  Facet #1 intersects facet #2 at triangles: (x.poly: byte 84, ?)"),
            1u);
}

TEST(DetectIntersections, CornerTouchingTheInteriorIsAnIntersection) {
  MeshData in = crossing_triangles();
  // The second triangle now only touches the first with one corner, inside it.
  in.points = {0, 0, 0, 2, 0, 0, 0, 2, 0, 0.5, 0.5, 0, 0.5, 0.5, 1, 1.5, 0.5, 1};
  const Detection r = detect(in);
  EXPECT_EQ(count_lines(r, "  Facet #"), 1u);
  EXPECT_EQ(r.out.num_trifaces(), 2u);
}

TEST(DetectIntersections, OverlappingCubesListEachTriangleOnce) {
  MeshData in = one_based();
  add_cube(in, 0, 0, 0, 1, 1);
  add_cube(in, 0.5, 0.5, 0.5, 1, 7);
  const Detection r = detect(in);
  const std::size_t pairs = count_lines(r, "  Facet #");
  EXPECT_GT(pairs, 0u);
  EXPECT_EQ(r.lines.back(),
            "!! Found " + std::to_string(pairs) + " pairs of faces are intersecting.");
  // Each pair line names two facets of different cubes (1-6 and 7-12).
  const std::regex pair_line(R"(  Facet #([1-6]) intersects facet #([7-9]|1[0-2]) at triangles:)");
  for (const auto& l : r.lines) {
    if (l.rfind("  Facet #", 0) != 0) continue;
    EXPECT_TRUE(std::regex_match(l, pair_line)) << l;
  }

  std::set<std::vector<int>> seen;
  for (std::size_t t = 0; t < r.out.num_trifaces(); ++t) {
    std::vector<int> c(r.out.trifaces.begin() + 3 * t, r.out.trifaces.begin() + 3 * t + 3);
    std::sort(c.begin(), c.end());
    EXPECT_TRUE(seen.insert(c).second) << "triangle listed twice";
    // A triangle's marker is its facet's: corners of the first cube carry markers 1-6.
    const bool first_cube = c[2] < 8;
    const int marker = r.out.triface_markers[t];
    EXPECT_TRUE(first_cube ? marker >= 1 && marker <= 6 : marker >= 7 && marker <= 12) << marker;
  }
  EXPECT_LE(r.out.num_trifaces(), 2 * pairs);
  EXPECT_EQ(r.out.triface_markers.size(), r.out.num_trifaces());
  EXPECT_EQ(r.out.num_points(), 16u);
}

TEST(DetectIntersections, DuplicatePointsAreNamedByTheirFirstOccurrence) {
  MeshData in = crossing_triangles();
  // Point 7 (0-based 6) repeats point 4 (0-based 3); the second facet uses the copy.
  in.points.insert(in.points.end(), {0.2, 0.2, -1});
  in.facets[1].polygons[0] = {6, 4, 5};
  const Detection r = detect(in);
  ASSERT_EQ(r.out.num_trifaces(), 2u);
  EXPECT_EQ(std::set<int>(r.out.trifaces.begin() + 3, r.out.trifaces.end()),
            (std::set<int>{3, 4, 5}));
  EXPECT_EQ(r.out.num_points(), 7u);  // every input point, the copy too
}

TEST(DetectIntersections, MalformedPolygonIsAnInputError) {
  MeshData in = crossing_triangles();
  in.facets[0].polygons[0] = {0, 1, 1};
  try {
    detect(in);
    FAIL() << "a polygon with a repeated corner was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input) << e.what();
  }
}

TEST(DetectIntersections, TetrahedralizeDispatchesPdAndRefusesDWithoutP) {
  const MeshData in = crossing_triangles();
  std::vector<std::string> lines;
  const LogSink log = [&](std::string_view l) { lines.emplace_back(l); };
  const MeshData out = tetrahedralize("pd", in, log);
  EXPECT_EQ(out.num_trifaces(), 2u);
  EXPECT_TRUE(out.tets.empty());
  EXPECT_FALSE(lines.empty());

  lines.clear();
  EXPECT_EQ(tetrahedralize("pdQ", in, log).num_trifaces(), 2u);
  EXPECT_TRUE(lines.empty()) << "-Q must silence the pair list";

  try {
    tetrahedralize("d", in, log);
    FAIL() << "-d without -p was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Usage) << e.what();
  }
}

}  // namespace
}  // namespace tetmesh::cdt
