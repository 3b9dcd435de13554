// -Y and -YY (cdt/suppress_steiner.h): the generated PLC families of random_plc_fixtures.h,
// meshed so that no Steiner point lies on the domain's boundary (-Y) or on any facet (-YY).
// Each mesh must pass the same properties as a plain -p mesh (plc_properties.h: valid, volume,
// every facet's area covered by faces with its marker), and every output face on a protected
// facet must have input points only as corners. The suite also checks that the plain -p meshes
// of these families do put Steiner points on those facets, so the removal is exercised.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "plc_properties.h"
#include "random_plc_fixtures.h"
#include "tetmesh/error.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::test {
namespace {

// Output faces (as listed in .face) with a corner that is not an input point: on the domain's
// boundary only (boundary_only), or on any facet.
std::size_t faces_with_steiner_corners(const MeshData& in, const MeshData& out, bool boundary_only) {
  // A face is on the boundary when only one tet has it.
  std::map<std::array<int, 3>, int> uses;
  for (std::size_t t = 0; t < out.num_tets(); ++t)
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f;
      int k = 0;
      for (int c = 0; c < 4; ++c)
        if (c != skip) f[static_cast<std::size_t>(k++)] = out.tets[4 * t + static_cast<std::size_t>(c)];
      std::sort(f.begin(), f.end());
      ++uses[f];
    }
  std::size_t found = 0;
  const int inputs = static_cast<int>(in.num_points());
  for (std::size_t i = 0; i < out.num_trifaces(); ++i) {
    std::array<int, 3> f{out.trifaces[3 * i], out.trifaces[3 * i + 1], out.trifaces[3 * i + 2]};
    std::sort(f.begin(), f.end());
    if (boundary_only && uses[f] != 1) continue;
    if (f[2] >= inputs) ++found;  // output points: the input ones first, then Steiner points
  }
  return found;
}

struct Tally {
  std::size_t cases = 0, refused = 0, plain_with_steiner = 0;
};

// Meshes c with -p<level Y>, checks it, and with plain -p counts boundary Steiner points.
void check_case(const PlcCase& c, int level, Tally& tally) {
  const std::string y = level == 1 ? "Y" : "YY";
  const bool boundary_only = level == 1;
  ++tally.cases;
  const MeshData plain = tetrahedralize("pQ", c.in);
  if (faces_with_steiner_corners(c.in, plain, boundary_only) > 0) ++tally.plain_with_steiner;
  MeshData out;
  try {
    out = tetrahedralize("pQ" + y, c.in);
  } catch (const Error& e) {
    // The only allowed failure: a point -Y could not take out, named in the message.
    EXPECT_EQ(e.kind(), ErrorKind::Infeasible) << c.name << ": " << e.what();
    EXPECT_NE(std::string(e.what()).find("cannot be kept off the boundary"), std::string::npos)
        << c.name << ": " << e.what();
    ++tally.refused;
    return;
  }
  const std::vector<std::string> problems = check_plc_mesh(c.in, out, c.expected);
  std::string text;
  for (const auto& p : problems) text += "\n  " + p;
  EXPECT_TRUE(problems.empty()) << c.name << " (-p" << y << "):" << text;
  EXPECT_EQ(faces_with_steiner_corners(c.in, out, boundary_only), 0u)
      << c.name << " (-p" << y << "): faces on protected facets with Steiner corners";
}

std::vector<PlcCase> families() {
  std::vector<PlcCase> cases;
  Random r(11);
  for (int levels : {1, 2, 3})
    for (double bump : {0.2, 0.4})
      for (int k = 0; k < 2; ++k) cases.push_back(star_polyhedron(r, levels, bump, k));
  for (int n : {3, 4, 6})
    for (int k : {-10, -5, 5, 10}) cases.push_back(twisted_prism(n, 0.9 * 180.0 / n * k / 12));
  cases.push_back(comb(4, 0.05, 0.5));
  cases.push_back(comb(10, 0.01, 0.8));
  cases.push_back(comb(16, 0.002, 0.9));
  for (double degrees : {5.0, 2.0, 1.0}) cases.push_back(wedge_fan(1, degrees, 2.0));
  for (int n = 0; n < 3; ++n) cases.push_back(box_with_box_hole(r, n));
  for (int n = 0; n < 2; ++n) cases.push_back(tunnel_box(r, n));
  return cases;
}

TEST(KeepBoundary, MinusYKeepsTheDomainBoundaryFreeOfSteinerPoints) {
  Tally tally;
  for (const PlcCase& c : families()) check_case(c, 1, tally);
  std::printf("-Y: %zu cases, %zu with boundary Steiner points under plain -p, %zu refused\n",
              tally.cases, tally.plain_with_steiner, tally.refused);
  EXPECT_GE(tally.plain_with_steiner, 10u) << "too few cases exercise the removal";
  EXPECT_EQ(tally.refused, 0u);
}

TEST(KeepBoundary, MinusYYKeepsEveryFacetFreeOfSteinerPoints) {
  Tally tally;
  Random r(12);
  std::vector<PlcCase> cases = families();
  // Internal facets: adjacent boxes and wedges sharing facets.
  for (int n = 0; n < 2; ++n) cases.push_back(stacked_boxes_with_holed_internal_facet(r));
  cases.push_back(wedge_fan(5, 5.0, 1.5));
  for (const PlcCase& c : cases) check_case(c, 2, tally);
  std::printf("-YY: %zu cases, %zu with facet Steiner points under plain -p, %zu refused\n",
              tally.cases, tally.plain_with_steiner, tally.refused);
  EXPECT_GE(tally.plain_with_steiner, 10u) << "too few cases exercise the removal";
  EXPECT_EQ(tally.refused, 0u);
}

// corpora/regressions/twisted-prism-steiner-blowup.poly: plain -p puts 954 Steiner points on
// its boundary, and facets 1-2-5 and 2-3-5 meet at a dihedral angle of about 2 degrees. The last
// point on segment 2-5 had a star whose part in that wedge, crowded by the interior points that
// earlier removals put there, no single point sees (its kernel is empty to 1e-14): -Y refused it
// (exit 4) until the points left when a pass removes nothing are retried after the interior
// points added so far are taken out again (suppress_steiner.cpp). tetgen -pY meshes it.
TEST(KeepBoundary, TwistedPrismWithAThinWedgeMeshesWithMinusY) {
  PlcBuilder b;
  const double xyz[6][3] = {{7, 5, 2.5}, {2, 6.5, 0.5}, {2.5, 0, 2.5},
                            {7, 5, 7},   {1, 4.5, 7},   {7.5, 1, 8.5}};
  int id[6];
  for (int k = 0; k < 6; ++k) id[k] = b.point(xyz[k][0], xyz[k][1], xyz[k][2]);
  const int triangles[8][3] = {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3},
                               {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}};
  for (const auto& t : triangles) b.facet({{id[t[0]], id[t[1]], id[t[2]]}});
  PlcCase c;
  c.name = "twisted-prism-steiner-blowup";
  c.in = b.mesh();
  c.expected = expected_from_plc(c.in);
  ASSERT_TRUE(c.expected.volume.has_value());
  const MeshData plain = tetrahedralize("pQ", c.in);
  EXPECT_GT(faces_with_steiner_corners(c.in, plain, true), 0u) << "plain -p needs no removal";
  const MeshData out = tetrahedralize("pQY", c.in);
  const std::vector<std::string> problems = check_plc_mesh(c.in, out, c.expected);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems[0]);
  EXPECT_EQ(faces_with_steiner_corners(c.in, out, true), 0u);
}

// -Y's enclosing box lies 1000 PLC sizes out; for coordinates near the end of the double range
// it is brought closer so its corners stay finite (at 1e306 they were infinite: flat tets),
// and where no room is left at all -Y is refused as an Input error naming the coordinates.
PlcCase box_at(double lo, double hi) {
  PlcBuilder b;
  const double l[3] = {lo, lo, lo}, h[3] = {hi, hi, hi};
  box_facets(b, l, h);
  PlcCase c;
  c.in = b.mesh();
  c.expected = b.expected();
  c.expected.volume = static_cast<long double>(hi - lo) * (hi - lo) * (hi - lo);
  return c;
}

TEST(KeepBoundary, HugeCoordinatesKeepTheEnclosingBoxFinite) {
  for (double scale : {1e305, 1e306}) {
    const PlcCase c = box_at(scale, 3 * scale);
    for (const char* s : {"pQY", "pQYY"}) {
      const MeshData out = tetrahedralize(s, c.in);
      const std::vector<std::string> problems = check_plc_mesh(c.in, out, c.expected);
      EXPECT_TRUE(problems.empty()) << s << " at " << scale << ": " << (problems.empty() ? "" : problems[0]);
      for (double x : out.points) EXPECT_TRUE(std::isfinite(x)) << s << " at " << scale;
    }
  }
  // Spanning -1.5e308..1.5e308 its extent overflows (so do its facets' normals, to NaN, where
  // plc::find_facet_plane once read before the points under ASan): refused up front.
  const PlcCase far = box_at(-1.5e308, 1.5e308);
  try {
    tetrahedralize("pQ", far.in);
    ADD_FAILURE() << "-p meshed a box spanning -1.5e308..1.5e308";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input) << e.what();
    EXPECT_NE(std::string(e.what()).find("wider than the largest double"), std::string::npos)
        << e.what();
  }
  // 1.2e308..1.5e308 has a finite extent but no room for -Y's box beyond it.
  const PlcCase high = box_at(1.2e308, 1.5e308);
  try {
    tetrahedralize("pQY", high.in);
    ADD_FAILURE() << "-Y meshed a box reaching 1.5e308";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Input) << e.what();
    EXPECT_NE(std::string(e.what()).find("leave no room"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tetmesh::test
