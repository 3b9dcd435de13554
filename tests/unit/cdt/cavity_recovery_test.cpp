// Facet recovery by cavity retriangulation (cavity_recovery.cpp, cavity_fill.h): the fill of a
// given cavity, and whole recoveries that would need many Steiner points the conforming way.
#include <gtest/gtest.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_set>

#include "cdt/carve_domain.h"
#include "cdt/cavity_fill.h"
#include "cdt/cavity_region.h"
#include "cdt/cavity_tets.h"
#include "cdt/cdt_check.h"
#include "cdt/cdt_mesh.h"
#include "cdt/recovery.h"
#include "plc_fixtures.h"
#include "recovery_checks.h"
#include "predicates/predicates.h"

namespace tetmesh::cdt {
namespace {

using Triple = std::array<VertexId, 3>;

bool no_region(const Triple&) { return false; }

using test::surface_volume;
using test::tet_volume;

// The 6-point twisted prism of corpora/regressions/twisted-prism-steiner-blowup.poly.gz: the
// conforming recovery put 954 Steiner points into it.
plc::Plc twisted_prism() {
  const std::vector<double> pts = {7, 5, 2.5, 2, 6.5, 0.5, 2.5, 0, 2.5,
                                   7, 5, 7,   1, 4.5, 7,   7.5, 1, 8.5};
  return test::make_plc(pts, {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3},
                              {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}});
}

using Outcome = test::Recovered;

// Recovers with or without cavities, checks what any correct result must satisfy
// (recovery_checks.h), and that the kept tets fill the PLC's volume.
Outcome recover(const plc::Plc& plc, bool cavity) {
  const Outcome r = test::recover_and_check(plc, cavity);
  const double expected = surface_volume(plc);
  EXPECT_NEAR(r.volume, expected, 1e-12 * expected);
  return r;
}

TEST(CavityFill, FillsAnOctahedronAndRefusesAnOpenSurface) {
  // An octahedron around the origin, its faces oriented inward.
  std::vector<double> pts = {1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1};
  CdtMesh mesh(pts);
  std::vector<Triple> faces;
  const VertexId x[2] = {0, 1}, y[2] = {2, 3}, z[2] = {4, 5};
  for (VertexId a : x)
    for (VertexId b : y)
      for (VertexId c : z) {
        Triple t{a, b, c};
        // Inward: (t, origin) positive, i.e. orient3d(t, origin) < 0.
        const double o[3] = {0, 0, 0};
        if (predicates::orient3d(mesh.point(a), mesh.point(b), mesh.point(c), o) > 0)
          std::swap(t[1], t[2]);
        faces.push_back(t);
      }
  const std::vector<VertexId> verts = {0, 1, 2, 3, 4, 5};
  const CavityFill fill = fill_cavity(mesh, verts, faces, no_region);
  ASSERT_TRUE(fill.ok);
  double volume = 0;
  for (const auto& t : fill.tets) {
    const double v = tet_volume(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(t[3]));
    EXPECT_GT(v, 0);
    volume += v;
  }
  EXPECT_NEAR(volume, 4.0 / 3.0, 1e-15);
  // Outward orientation: the inner sides are outside, the flood reaches the hull.
  std::vector<Triple> outward = faces;
  for (Triple& t : outward) std::swap(t[1], t[2]);
  EXPECT_FALSE(fill_cavity(mesh, verts, outward, no_region).ok);
  // One face left out: not closed.
  std::vector<Triple> open(faces.begin() + 1, faces.end());
  EXPECT_FALSE(fill_cavity(mesh, verts, open, no_region).ok);
}

TEST(CavityFill, ReportsAMissingFaceAndChoosesTheRegionsTriangulation) {
  // A square pyramid (a non-cocircular base quad, apex above). Its Delaunay tetrahedralization
  // splits the base along one diagonal; listed along the other, the base triangles are missing.
  std::vector<double> pts = {0, 0, 0, 2, 0, 0, 2.2, 2.1, 0, 0, 2, 0, 1, 1, 1};
  CdtMesh mesh(pts);
  const bool diagonal_02 = mesh.find_edge(0, 2);
  const VertexId a = diagonal_02 ? 1 : 0, b = diagonal_02 ? 3 : 2;  // the non-Delaunay diagonal
  const VertexId c = diagonal_02 ? 0 : 1, d = diagonal_02 ? 2 : 3;
  std::vector<Triple> faces = {{a, b, c}, {a, b, d}, {a, c, 4}, {c, b, 4}, {b, d, 4}, {d, a, 4}};
  const double inside[3] = {1.05, 1.0, 0.3};
  for (Triple& t : faces)
    if (predicates::orient3d(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), inside) > 0)
      std::swap(t[1], t[2]);
  const std::vector<VertexId> verts = {0, 1, 2, 3, 4};
  const CavityFill fixed = fill_cavity(mesh, verts, faces, no_region);
  EXPECT_FALSE(fixed.ok);
  ASSERT_EQ(fixed.missing.size(), 2u);  // both triangles on the other diagonal
  EXPECT_EQ(fixed.missing[0], 0);
  EXPECT_EQ(fixed.missing[1], 1);
  // The base as a flexible region: the fill takes the Delaunay diagonal's triangles.
  const std::vector<Triple> sides(faces.begin() + 2, faces.end());
  auto on_base = [](const Triple& t) { return t[0] < 4 && t[1] < 4 && t[2] < 4; };
  const CavityFill flexible = fill_cavity(mesh, verts, sides, on_base);
  ASSERT_TRUE(flexible.ok);
  ASSERT_EQ(flexible.region_faces.size(), 2u);
  for (const Triple& t : flexible.region_faces) {
    const bool has_c = t[0] == c || t[1] == c || t[2] == c;
    const bool has_d = t[0] == d || t[1] == d || t[2] == d;
    EXPECT_TRUE(has_c && has_d);  // on the diagonal c-d
    // Oriented inward (the apex side): orient3d < 0 with the apex.
    EXPECT_LT(predicates::orient3d(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(4)), 0);
  }
  double volume = 0;
  for (const auto& t : flexible.tets)
    volume += tet_volume(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(t[3]));
  // The base quad's area (shoelace) times height 1 over 3.
  const double area = 0.5 * ((0 * 0 - 2 * 0) + (2 * 2.1 - 2.2 * 0) + (2.2 * 2 - 0 * 2.1) + (0 * 0 - 0 * 2));
  EXPECT_NEAR(volume, area / 3, 1e-14);
}

// The steps of cavity_recovery.cpp on a hand-made cavity: a convex quad in z = 0 (the region,
// cut along 0-2), a short edge 4-5 through it (so the quad is no union of mesh faces), points
// around. Enlargement and the give-ups are reached by no corpus file and no generated PLC
// tried (1,199 of random_plc_fixtures' families), so they are tested here, step by step.
TEST(CavitySteps, CollectSplitAndEnlarge) {
  const std::vector<double> pts = {0,   0,   0,    1,  0,   0,   1.2, 1.1, 0,   0,   1, 0,
                                   0.5, 0.5, 0.1,  0.5, 0.5, -0.1, 0.5, 0.5, 2.5, 3, 0.5, 0.8,
                                   -2,  0.5, -0.7, 0.5, 3,   0.4,  0.6, -2,  -0.3};
  CdtMesh mesh(pts);
  ASSERT_TRUE(mesh.find_edge(4, 5));
  plc::PlcFacet facet;
  facet.drop_axis = 2;
  const double* plane[3] = {mesh.point(0), mesh.point(1), mesh.point(2)};
  std::unordered_set<std::uint64_t> outline;
  for (int k = 0; k < 4; ++k) outline.insert(edge_key(k, (k + 1) % 4));
  const std::vector<std::pair<int, Triple>> missing = {{7, {0, 1, 2}}, {9, {0, 2, 3}}};
  const std::optional<MissingRegion> region =
      MissingRegion::collect(mesh, facet, plane, 9, missing, outline);
  ASSERT_TRUE(region);
  EXPECT_EQ(region->ids(), (std::vector<int>{9, 7}));  // joined across 0-2, not a subsegment
  EXPECT_EQ(region->vertices(), (std::vector<VertexId>{0, 1, 2, 3}));
  EXPECT_EQ(region->side(4), 1);
  EXPECT_EQ(region->side(5), -1);
  EXPECT_EQ(region->side(0), 0);
  EXPECT_TRUE(region->triangulated_by(region->up()));
  EXPECT_TRUE(region->triangulated_by({region->upward({1, 3, 0}), region->upward({1, 2, 3})}));
  EXPECT_FALSE(region->triangulated_by({region->up()[0]}));  // half of it
  EXPECT_TRUE(region->covers({1, 3, 2}));
  EXPECT_FALSE(region->covers({0, 1, 4}));

  std::optional<Cavity> cavity = collect_cavity(mesh, *region, 1000);
  ASSERT_TRUE(cavity);
  for (TetId t : mesh.star_of_edge(4, 5)) EXPECT_TRUE(cavity->contains(t));  // 4-5 crosses R
  for (TetId t : cavity->tets) EXPECT_FALSE(mesh.tets().is_ghost(t));
  EXPECT_FALSE(collect_cavity(mesh, *region, cavity->tets.size() - 1));  // over the limit

  const std::optional<CavityParts> parts = split_cavity(mesh, *cavity, *region);
  ASSERT_TRUE(parts);
  for (int part = 0; part < 2; ++part) {
    const int sign = part == 0 ? 1 : -1;
    const std::vector<VertexId>& v = parts->vertices[part];
    for (VertexId r : region->vertices()) EXPECT_TRUE(std::binary_search(v.begin(), v.end(), r));
    EXPECT_TRUE(std::binary_search(v.begin(), v.end(), part == 0 ? 4 : 5));
    ASSERT_EQ(parts->boundary[part].size(), parts->behind[part].size());
    for (std::size_t i = 0; i < parts->boundary[part].size(); ++i) {
      int off = 0;
      for (VertexId w : parts->boundary[part][i]) {
        EXPECT_NE(region->side(w), -sign);
        off += region->side(w) != 0;
      }
      EXPECT_GT(off, 0);
      EXPECT_TRUE(cavity->contains(delaunay::tet_of(parts->behind[part][i])));
      EXPECT_FALSE(cavity->contains(delaunay::tet_of(mesh.tets().neighbor(parts->behind[part][i]))));
    }
  }

  // A fill that lacks nothing enlarges nothing: the recovery gives up instead.
  CavityFill fill[2];
  EXPECT_FALSE(enlarge_cavity(mesh, *parts, fill, *region, *cavity));
  // A lacking face whose tet behind lies above the plane: that tet joins the cavity.
  int grow = -1;
  for (std::size_t i = 0; i < parts->behind[0].size() && grow < 0; ++i) {
    const TetId n = delaunay::tet_of(mesh.tets().neighbor(parts->behind[0][i]));
    if (mesh.tets().is_ghost(n)) continue;
    bool above = true;
    for (int k = 0; k < 4; ++k) above = above && region->side(mesh.tets().vertices(n)[k]) >= 0;
    if (above) grow = static_cast<int>(i);
  }
  ASSERT_GE(grow, 0);
  const FaceHandle face = parts->behind[0][static_cast<std::size_t>(grow)];
  const TetId behind = delaunay::tet_of(mesh.tets().neighbor(face));
  fill[0].missing = {grow};
  Cavity marked = *cavity;
  ASSERT_TRUE(enlarge_cavity(mesh, *parts, fill, *region, *cavity));
  EXPECT_TRUE(cavity->contains(behind));
  EXPECT_EQ(cavity->tets.back(), behind);
  // The same face marked (a subface there would be lost): refused.
  mesh.set_face_mark(face, 0);
  EXPECT_FALSE(enlarge_cavity(mesh, *parts, fill, *region, marked));
  mesh.set_face_mark(face, kNoSubface);
  // Asked to grow the part below through that face: its tet is above, refused.
  CavityFill wrong[2];
  std::vector<FaceHandle> swapped = parts->behind[0];
  CavityParts flipped = *parts;
  flipped.behind[1] = swapped;
  wrong[1].missing = {grow};
  EXPECT_FALSE(enlarge_cavity(mesh, flipped, wrong, *region, marked));
}

TEST(CavityRecovery, TwistedPrismNeedsTensOfSteinerPointsNotHundreds) {
  const plc::Plc prism = twisted_prism();
  const Outcome conforming = recover(prism, false);
  const Outcome cavity = recover(prism, true);
  constexpr std::size_t kBound = 30;
  EXPECT_GT(conforming.steiner, kBound);  // 954 when this test was written
  EXPECT_LE(cavity.steiner, kBound);
  EXPECT_GT(cavity.stats.cavities, 0u);
  EXPECT_EQ(cavity.stats.steiner_on_facets, 0u);
}

// A cavity bigger than the old limit of 20000 tets (corpora/regressions/
// facet-crossed-by-20000-tets.poly.gz): an internal square facet with 6000 loose points within
// 1e-3 of it. One cavity must recover it; giving up put 347 facet points in, one by one.
TEST(CavityRecovery, AFacetCrossedByMoreThan20000Tets) {
  std::vector<double> pts = {-1, -1, -1, 1, -1, -1, 1, 1, -1, -1, 1, -1, -1, -1, 1, 1, -1, 1,
                             1,  1,  1,  -1, 1, 1, -0.9, -0.9, 0, 0.9, -0.9, 0, 0.9, 0.9, 0,
                             -0.9, 0.9, 0};
  std::uint64_t state = 3;
  auto next = [&](int lo, int hi) {  // SplitMix64, uniform in [lo, hi]
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return lo + static_cast<int>(z % static_cast<std::uint64_t>(hi - lo + 1));
  };
  for (int i = 0; i < 6000; ++i) {
    pts.push_back(next(-8500, 8500) / 1e4);
    pts.push_back(next(-8500, 8500) / 1e4);
    pts.push_back((next(0, 1) ? 1 : -1) * next(100, 1000) / 1e6);
  }
  const plc::Plc box = test::make_plc(pts, {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5},
                                            {2, 3, 7, 6}, {3, 0, 4, 7}, {8, 9, 10, 11}});
  const Outcome o = test::recover_and_check(box);
  EXPECT_NEAR(o.volume, 8.0, 1e-12);
  EXPECT_EQ(o.stats.cavity_failures, 0u);
  EXPECT_EQ(o.stats.steiner_on_facets, 0u);
  EXPECT_GT(o.stats.cavity_tets, 20000u);
}

TEST(CavityRecovery, SchoenhardtPolyhedraAndBumpySpheres) {
  for (double twist : {30.0, -30.0, 10.0, 50.0}) {
    SCOPED_TRACE(twist);
    const Outcome o = recover(test::schoenhardt(twist), true);
    // Turned counterclockwise, the prism is Schoenhardt's: no tetrahedralization without
    // Steiner points. Turned the other way its diagonals are convex.
    if (twist > 0) {
      EXPECT_GT(o.steiner, 0u);
    }
  }
  for (unsigned seed : {1u, 2u, 3u}) {
    SCOPED_TRACE(seed);
    const plc::Plc sphere = test::bumpy_sphere(2, 0.3, seed);
    const Outcome conforming = recover(sphere, false);
    const Outcome cavity = recover(sphere, true);
    EXPECT_LE(cavity.steiner, conforming.steiner);
  }
}

}  // namespace
}  // namespace tetmesh::cdt
