// PLC refusals lead with the facet's place in its file ("c.poly:14: facet 2 is not planar ..."),
// as the readers' own errors do; facets built in memory keep the plain messages (build_plc_test).
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "plc/plc.h"
#include "tetmesh/error.h"
#include "tetmesh/io.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::plc {
namespace {

// The unit cube as a .poly (points from 1), corner 8 at height `z8`, facet f's header on line
// 10 + 2 f (f from 1). `first_facet` replaces the first facet's polygon line.
std::string cube_poly(const std::string& z8, const std::string& first_facet = "4 1 2 3 4") {
  return "# cube\n8 3 0 0\n1 0 0 0\n2 1 0 0\n3 1 1 0\n4 0 1 0\n5 0 0 1\n6 1 0 1\n7 1 1 1\n"
         "8 0 1 " + z8 + "\n6 0\n1\n" + first_facet +
         "\n1\n4 5 6 7 8\n1\n4 1 2 6 5\n1\n4 2 3 7 6\n1\n4 3 4 8 7\n1\n4 4 1 5 8\n0\n";
}

std::string refusal(const MeshData& m) {
  try {
    build_plc(m, Options{});
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input) << e.what();
    return e.what();
  }
  return "";
}

std::string poly_refusal(const std::string& text) {
  MeshData m;
  io::parse_poly(text, "c.poly", m);
  return refusal(m);
}

bool starts_with(const std::string& s, const std::string& prefix) {
  return s.rfind(prefix, 0) == 0;
}

TEST(FacetPlaces, NonPlanarPolyFacetNamesItsLine) {
  const std::string why = poly_refusal(cube_poly("1.01"));
  EXPECT_TRUE(starts_with(why, "c.poly:14: facet 2 is not planar: point ")) << why;
  EXPECT_NE(why.find("is off the plane of points"), std::string::npos) << why;
  EXPECT_EQ(poly_refusal(cube_poly("1")), "");  // the same cube, planar
}

TEST(FacetPlaces, NonPlanarOffFaceNamesItsLine) {
  const std::string text = "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n"
                           "0 1 1.01\n4 0 1 2 3\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n"
                           "4 2 3 7 6\n4 3 0 4 7\n";
  MeshData m;
  io::parse_off(text, "c.off", m);
  const std::string why = refusal(m);
  EXPECT_TRUE(starts_with(why, "c.off:12: facet 1 is not planar: point ")) << why;
}

TEST(FacetPlaces, DegeneratePolygonsNameTheirFacetLine) {
  EXPECT_EQ(poly_refusal(cube_poly("1", "4 1 2 2 3")), "c.poly:12: facet 1 polygon 1: corner 2 repeats");
  EXPECT_EQ(poly_refusal(cube_poly("1", "3 1 2 2")), "c.poly:12: facet 1 polygon 1: corner 2 repeats");
  EXPECT_EQ(poly_refusal(cube_poly("1", "3 1 2 1")), "c.poly:12: facet 1 polygon 1: corner 1 repeats");
  std::string collinear = cube_poly("1");
  collinear.replace(collinear.find("4 0 1 0\n"), 8, "4 2 0 0\n");  // point 4 on the line of 1, 2
  EXPECT_EQ(poly_refusal(collinear.replace(collinear.find("\n4 1 2 3 4\n"), 11, "\n3 1 2 4\n")),
            "c.poly:12: facet 1 polygon 1 has zero area");
  EXPECT_EQ(poly_refusal(cube_poly("1", "4 1 3 2 4")),
            "c.poly:12: facet 1 polygon 1 crosses itself: edges 1-3 and 2-4 cross");
}

TEST(FacetPlaces, MergedCornersNameTheirFacetLine) {
  // Point 4 moved onto point 1: the bottom's edge 4-1 has zero length.
  std::string text = cube_poly("1");
  text.replace(text.find("4 0 1 0\n"), 8, "4 0 0 0\n");
  EXPECT_EQ(poly_refusal(text), "c.poly:12: facet 1 polygon 1: edge 4-1 has zero length");
}

TEST(FacetPlaces, CrossingFacetsNameBothLines) {
  // Two cubes, the second shifted by half a side: their facets cross.
  std::string text = "16 3 0 0\n";
  for (int c = 0; c < 2; ++c)
    for (int i = 0; i < 8; ++i)
      text += std::to_string(8 * c + i + 1) + " " + std::to_string((i & 1) + 0.5 * c) + " " +
              std::to_string(((i >> 1) & 1) + 0.5 * c) + " " + std::to_string((i >> 2) + 0.5 * c) +
              "\n";
  text += "12 0\n";  // line 18; facet f (from 1) on line 17 + 2 f
  const char* quads[6] = {"1 3 4 2", "5 6 8 7", "1 2 6 5", "3 7 8 4", "1 5 7 3", "2 4 8 6"};
  for (int c = 0; c < 2; ++c)
    for (const char* q : quads) {
      text += "1\n4";
      for (const char* p = q; *p; ++p)
        if (*p != ' ') text += " " + std::to_string(*p - '0' + 8 * c);
      text += "\n";
    }
  text += "0\n";
  MeshData m;
  io::parse_poly(text, "two.poly", m);
  std::string why;
  try {
    tetrahedralize("pQ", m);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Infeasible);
    why = e.what();
  }
  const std::regex pair(R"(facets (\d+) \(two\.poly:(\d+)\) and (\d+) \(two\.poly:(\d+)\) \w+)");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(why, match, pair)) << why;
  EXPECT_EQ(std::stoi(match[2]), 17 + 2 * std::stoi(match[1])) << why;
  EXPECT_EQ(std::stoi(match[4]), 17 + 2 * std::stoi(match[3])) << why;
}

TEST(FacetPlaces, FacetsWithoutSourcesKeepThePlainMessage) {
  MeshData m;
  io::parse_poly(cube_poly("1.01"), "c.poly", m);
  m.facet_sources.clear();
  EXPECT_TRUE(starts_with(refusal(m), "facet 2 is not planar: point ")) << refusal(m);
}

}  // namespace
}  // namespace tetmesh::plc
