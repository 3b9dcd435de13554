// Property suite for -p through the public API: many generated PLCs (random_plc_fixtures.h),
// each meshed with tetrahedralize("pQ...") and held to plc_properties.h (valid mesh, volume =
// enclosed volume, every facet's area covered by output faces with its marker, boundary faces
// on facets), plus what its family adds: region attributes, isolated points and segments in
// the mesh.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <array>
#include <string>
#include <vector>

#include "plc_properties.h"
#include "random_plc_fixtures.h"
#include "tetmesh/error.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::test {
namespace {

std::string joined(const std::vector<std::string>& problems) {
  std::string s;
  for (const auto& p : problems) s += "\n  " + p;
  return s;
}

// Meshes the case, runs the shared checks; false (with a failure recorded) if meshing threw.
bool mesh_and_check(const PlcCase& c, const std::string& switches, MeshData& out) {
  try {
    out = tetrahedralize(switches, c.in);
  } catch (const Error& e) {
    ADD_FAILURE() << c.name << " (-" << switches << "): " << to_string(e.kind()) << " error: " << e.what();
    return false;
  }
  const std::vector<std::string> problems = check_plc_mesh(c.in, out, c.expected);
  EXPECT_TRUE(problems.empty()) << c.name << " (-" << switches << "):" << joined(problems);
  return true;
}

std::array<double, 3> centroid(const MeshData& out, std::size_t t) {
  std::array<double, 3> g{0, 0, 0};
  for (int k = 0; k < 4; ++k)
    for (std::size_t a = 0; a < 3; ++a)
      g[a] += out.points[3 * static_cast<std::size_t>(out.tets[4 * t + static_cast<std::size_t>(k)]) + a] / 4;
  return g;
}

int cell_index(const std::vector<double>& bounds, double x) {
  for (std::size_t i = 0; i + 1 < bounds.size(); ++i)
    if (x <= bounds[i + 1]) return static_cast<int>(i);
  return static_cast<int>(bounds.size()) - 2;
}

// Cell of the voxel grid holding each tet's centroid.
std::vector<int> tet_cells(const PlcCase& c, const MeshData& out) {
  const int nx = static_cast<int>(c.xs.size()) - 1, ny = static_cast<int>(c.ys.size()) - 1;
  std::vector<int> cells;
  for (std::size_t t = 0; t < out.num_tets(); ++t) {
    const auto g = centroid(out, t);
    cells.push_back(cell_index(c.xs, g[0]) + nx * (cell_index(c.ys, g[1]) + ny * cell_index(c.zs, g[2])));
  }
  return cells;
}

// Face-connected components of equally labelled cells: the regions facets bound.
std::vector<int> cell_components(const PlcCase& c) {
  const int nx = static_cast<int>(c.xs.size()) - 1, ny = static_cast<int>(c.ys.size()) - 1,
            nz = static_cast<int>(c.zs.size()) - 1;
  std::vector<int> comp(c.labels.size(), -1);
  int next = 0;
  for (std::size_t s = 0; s < c.labels.size(); ++s) {
    if (comp[s] >= 0 || c.labels[s] <= 0) continue;
    std::vector<int> stack = {static_cast<int>(s)};
    comp[s] = next;
    while (!stack.empty()) {
      const int v = stack.back();
      stack.pop_back();
      const int i = v % nx, j = v / nx % ny, k = v / (nx * ny);
      const int nb[6][3] = {{i - 1, j, k}, {i + 1, j, k}, {i, j - 1, k}, {i, j + 1, k}, {i, j, k - 1}, {i, j, k + 1}};
      for (const auto& n : nb) {
        if (n[0] < 0 || n[1] < 0 || n[2] < 0 || n[0] >= nx || n[1] >= ny || n[2] >= nz) continue;
        const std::size_t w = static_cast<std::size_t>(n[0] + nx * (n[1] + ny * n[2]));
        if (comp[w] >= 0 || c.labels[w] != c.labels[s]) continue;
        comp[w] = next;
        stack.push_back(static_cast<int>(w));
      }
    }
    ++next;
  }
  return comp;
}

void expect_region_attributes(const PlcCase& c, const MeshData& out) {
  ASSERT_EQ(out.num_tet_attributes, 1) << c.name;
  ASSERT_EQ(out.tet_attributes.size(), out.num_tets()) << c.name;
  const std::vector<int> cells = tet_cells(c, out);
  std::size_t wrong = 0;
  for (std::size_t t = 0; t < cells.size(); ++t)
    if (out.tet_attributes[t] != 10.0 * c.labels[static_cast<std::size_t>(cells[t])]) ++wrong;
  EXPECT_EQ(wrong, 0u) << c.name << ": tets whose attribute is not their cell's region point's";
}

// -AA without region points: one distinct nonzero attribute per region.
void expect_distinct_region_attributes(const PlcCase& c, const MeshData& out) {
  ASSERT_EQ(out.tet_attributes.size(), out.num_tets()) << c.name;
  const std::vector<int> comp = cell_components(c);
  const std::vector<int> cells = tet_cells(c, out);
  std::map<int, std::set<double>> attributes_of_region;
  for (std::size_t t = 0; t < cells.size(); ++t) {
    const int region = comp[static_cast<std::size_t>(cells[t])];
    ASSERT_GE(region, 0) << c.name << ": tet " << t << " in an empty or hole cell";
    attributes_of_region[region].insert(out.tet_attributes[t]);
  }
  std::set<double> seen;
  for (const auto& [region, values] : attributes_of_region) {
    EXPECT_EQ(values.size(), 1u) << c.name << ": region " << region << " has several attributes";
    const double v = *values.begin();
    EXPECT_NE(v, 0.0) << c.name << ": -AA left region " << region << " without an attribute";
    EXPECT_TRUE(seen.insert(v).second) << c.name << ": two regions share attribute " << v;
  }
}

void expect_isolated_points_and_segments(const PlcCase& c, const MeshData& out) {
  std::set<std::array<double, 3>> points;
  for (std::size_t i = 0; i < out.num_points(); ++i)
    points.insert({out.points[3 * i], out.points[3 * i + 1], out.points[3 * i + 2]});
  for (const auto& p : c.isolated)
    EXPECT_TRUE(points.count(p)) << c.name << ": isolated point " << p[0] << " " << p[1] << " " << p[2]
                                 << " is not a mesh vertex";
  std::set<std::pair<int, int>> edges;
  for (std::size_t t = 0; t < out.num_tets(); ++t)
    for (int a = 0; a < 4; ++a)
      for (int b = a + 1; b < 4; ++b) {
        const int u = out.tets[4 * t + static_cast<std::size_t>(a)], v = out.tets[4 * t + static_cast<std::size_t>(b)];
        edges.insert({std::min(u, v), std::max(u, v)});
      }
  for (const auto& s : c.segments) {
    // Mesh vertices on the segment (to rounding), ordered along it, must be joined by edges.
    const Vec3 a{s[0], s[1], s[2]}, b{s[3], s[4], s[5]};
    const Vec3 d = sub(b, a);
    const long double len2 = dot(d, d);
    std::vector<std::pair<long double, int>> on;
    for (std::size_t i = 0; i < out.num_points(); ++i) {
      const Vec3 p = vec_at(out.points, static_cast<int>(i));
      const long double t = dot(sub(p, a), d) / len2;
      if (t < -1e-12L || t > 1 + 1e-12L) continue;
      const Vec3 off = sub(p, {a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2]});
      if (dot(off, off) <= 1e-24L * len2) on.push_back({t, static_cast<int>(i)});
    }
    std::sort(on.begin(), on.end());
    ASSERT_GE(on.size(), 2u) << c.name << ": a segment's end points are not mesh vertices";
    EXPECT_NEAR(static_cast<double>(on.front().first), 0.0, 1e-12) << c.name;
    EXPECT_NEAR(static_cast<double>(on.back().first), 1.0, 1e-12) << c.name;
    for (std::size_t i = 0; i + 1 < on.size(); ++i) {
      const int u = on[i].second, v = on[i + 1].second;
      EXPECT_TRUE(edges.count({std::min(u, v), std::max(u, v)}))
          << c.name << ": segment piece " << i << " of " << on.size() - 1 << " is not a mesh edge";
    }
  }
}

std::vector<double> spaced(Random& r, int cells, bool integer) {
  std::vector<double> b = {0};
  for (int i = 0; i < cells; ++i) b.push_back(b.back() + (integer ? 1.0 : r.uniform(0.3, 2.0)));
  return b;
}

TEST(RandomPlc, AdjacentBoxesSharingFacesWithRegionPoints) {
  Random r(1);
  for (int n = 0; n < 120; ++n) {
    const int nx = 1 + r.below(3), ny = 1 + r.below(3), nz = 1 + r.below(2);
    std::vector<int> labels(static_cast<std::size_t>(nx * ny * nz));
    for (int& l : labels) l = r.below(4) == 0 ? 0 : 1 + r.below(3);
    if (std::all_of(labels.begin(), labels.end(), [](int l) { return l == 0; })) labels[0] = 1;
    const PlcCase c = voxel_case("adjacent boxes " + std::to_string(n), spaced(r, nx, false),
                                 spaced(r, ny, false), spaced(r, nz, false), labels, true);
    MeshData out;
    if (mesh_and_check(c, "pQA", out)) expect_region_attributes(c, out);
  }
}

TEST(RandomPlc, AdjacentBoxesGetDistinctRegionAttributesWithAA) {
  Random r(2);
  for (int n = 0; n < 80; ++n) {
    const int nx = 1 + r.below(3), ny = 1 + r.below(2), nz = 1 + r.below(3);
    std::vector<int> labels(static_cast<std::size_t>(nx * ny * nz));
    for (int& l : labels) l = r.below(5) == 0 ? 0 : 1 + r.below(2);
    if (std::all_of(labels.begin(), labels.end(), [](int l) { return l == 0; })) labels[0] = 1;
    const PlcCase c = voxel_case("AA boxes " + std::to_string(n), spaced(r, nx, false),
                                 spaced(r, ny, false), spaced(r, nz, false), labels, false);
    MeshData out;
    if (mesh_and_check(c, "pQAA", out)) expect_distinct_region_attributes(c, out);
  }
}

TEST(RandomPlc, IntegerGridBoxesAreCocircularEverywhere) {
  Random r(3);
  // Every unit face of a block of unit cubes is a facet: all vertices on a grid.
  for (int n = 0; n < 30; ++n) {
    const int nx = 1 + r.below(3), ny = 1 + r.below(3), nz = 1 + r.below(3);
    std::vector<int> labels(static_cast<std::size_t>(nx * ny * nz), 1);
    for (int& l : labels) l = 1 + r.below(2);
    const PlcCase c = voxel_case("integer cells " + std::to_string(n), spaced(r, nx, true),
                                 spaced(r, ny, true), spaced(r, nz, true), labels, true);
    MeshData out;
    if (mesh_and_check(c, "pQA", out)) expect_region_attributes(c, out);
  }
  for (const auto& size : std::vector<std::array<int, 3>>{{1, 1, 1}, {2, 2, 2}, {3, 2, 1}, {4, 4, 4}, {5, 1, 2}}) {
    const PlcCase c = integer_box_with_grid_points(size[0], size[1], size[2]);
    MeshData out;
    if (mesh_and_check(c, "pQ", out)) expect_isolated_points_and_segments(c, out);
  }
}

TEST(RandomPlc, BoxWithBoxShapedHole) {
  Random r(4);
  for (int n = 0; n < 40; ++n) {
    const PlcCase c = box_with_box_hole(r, n);
    MeshData out;
    mesh_and_check(c, "pQ", out);
  }
  // Hole cells inside a block of cells: the hole point removes the centre cell only.
  std::vector<int> labels(27, 1);
  labels[13] = -1;
  for (int l = 0; l < 27; l += 2)
    if (l != 13) labels[static_cast<std::size_t>(l)] = 2;
  const PlcCase c = voxel_case("3x3x3 cells, centre a hole", spaced(r, 3, false), spaced(r, 3, false),
                               spaced(r, 3, false), labels, true);
  MeshData out;
  if (mesh_and_check(c, "pQA", out)) expect_region_attributes(c, out);
}

TEST(RandomPlc, ThinSlabs) {
  Random r(5);
  for (double t : {1e-1, 1e-2, 1e-3, 1e-4, 1e-6})
    for (int points : {0, 6}) {
      const PlcCase c = thin_slab(r, t, points);
      MeshData out;
      if (mesh_and_check(c, "pQ", out)) expect_isolated_points_and_segments(c, out);
    }
}

TEST(RandomPlc, StarShapedPolyhedra) {
  Random r(6);
  int n = 0;
  for (int levels : {1, 2, 3})
    for (double bump : {0.05, 0.2, 0.4})
      for (int k = 0; k < 4; ++k) {
        const PlcCase c = star_polyhedron(r, levels, bump, n++);
        ASSERT_TRUE(c.expected.volume.has_value()) << c.name;
        MeshData out;
        mesh_and_check(c, "pQ", out);
      }
}

TEST(RandomPlc, TwistedPrismsSchoenhardtFamily) {
  for (int n : {3, 4, 5, 6}) {
    const double limit = 0.9 * 180.0 / n;
    for (int k = -12; k <= 12; ++k) {
      const PlcCase c = twisted_prism(n, limit * k / 12);
      ASSERT_TRUE(c.expected.volume.has_value()) << c.name;
      MeshData out;
      mesh_and_check(c, "pQ", out);
    }
  }
}

TEST(RandomPlc, CombWithManyThinSlots) {
  for (const auto& [slots, w, d] : std::vector<std::tuple<int, double, double>>{
           {4, 0.05, 0.5}, {10, 0.01, 0.8}, {16, 0.002, 0.9}, {24, 0.02, 0.3}, {8, 1e-4, 0.99}}) {
    const PlcCase c = comb(slots, w, d);
    MeshData out;
    mesh_and_check(c, "pQ", out);
  }
}

TEST(RandomPlc, ThinWedgesAtSmallDihedralAngles) {
  for (double degrees : {5.0, 4.0, 3.0, 2.0, 1.5, 1.0}) {
    const PlcCase one = wedge_fan(1, degrees, 2.0);
    MeshData out;
    mesh_and_check(one, "pQ", out);
    // A fan of wedges: internal facets meeting at the axis at small angles, one region each.
    const PlcCase fan = wedge_fan(5, degrees, 1.5);
    if (!mesh_and_check(fan, "pQA", out)) continue;
    ASSERT_EQ(out.tet_attributes.size(), out.num_tets());
    const double pi = std::acos(-1.0);
    std::size_t wrong = 0;
    for (std::size_t t = 0; t < out.num_tets(); ++t) {
      const auto g = centroid(out, t);
      const double angle = std::atan2(g[2], g[0]) * 180 / pi;
      if (out.tet_attributes[t] != 1 + std::floor(angle / degrees)) ++wrong;
    }
    EXPECT_EQ(wrong, 0u) << fan.name << ": tets with another wedge's attribute";
  }
}

TEST(RandomPlc, FacetsWithHolePolygonsAndFacetHolePoints) {
  Random r(7);
  for (int n = 0; n < 30; ++n) {
    const PlcCase c = tunnel_box(r, n);
    MeshData out;
    mesh_and_check(c, "pQ", out);
  }
  for (int n = 0; n < 10; ++n) {
    const PlcCase c = stacked_boxes_with_holed_internal_facet(r);
    MeshData out;
    if (mesh_and_check(c, "pQAA", out)) expect_distinct_region_attributes(c, out);
  }
}

TEST(RandomPlc, FacetsWithIsolatedPointsAndSegments) {
  Random r(8);
  for (int n = 0; n < 60; ++n) {
    const PlcCase c = box_with_points_and_segments(r, n);
    MeshData out;
    if (mesh_and_check(c, "pQ", out)) expect_isolated_points_and_segments(c, out);
  }
}

// The checks themselves must bite: each corruption of a correct mesh is reported.
TEST(RandomPlc, PropertyChecksReportBrokenMeshes) {
  Random r(9);
  const PlcCase c = box_with_box_hole(r, 0);
  MeshData out;
  ASSERT_TRUE(mesh_and_check(c, "pQ", out));
  ASSERT_GT(out.num_tets(), 2u);
  {
    MeshData bad = out;  // one tet missing: volume short, its neighbours' faces unmarked
    bad.tets.resize(bad.tets.size() - 4);
    const auto p = check_plc_mesh(c.in, bad, c.expected);
    EXPECT_GE(p.size(), 2u) << joined(p);
  }
  {
    MeshData bad = out;  // one tet inverted
    std::swap(bad.tets[0], bad.tets[1]);
    EXPECT_FALSE(check_plc_mesh(c.in, bad, c.expected).empty());
  }
  {
    MeshData bad = out;  // a face with a marker no facet has
    bad.triface_markers[0] = 7;
    EXPECT_FALSE(check_plc_mesh(c.in, bad, c.expected).empty());
  }
  {
    MeshData bad = out;  // two faces on different facets trade markers
    std::size_t other = 1;
    while (other < bad.triface_markers.size() && bad.triface_markers[other] == bad.triface_markers[0]) ++other;
    ASSERT_LT(other, bad.triface_markers.size());
    std::swap(bad.triface_markers[0], bad.triface_markers[other]);
    EXPECT_GE(check_plc_mesh(c.in, bad, c.expected).size(), 2u);  // off plane, areas
  }
  {
    Expected e = c.expected;  // a volume off by a relative 1e-9
    *e.volume *= 1 + 1e-9L;
    EXPECT_EQ(check_plc_mesh(c.in, out, e).size(), 1u);
  }
  // The derived expectations: a cube's enclosed volume, none for an open or doubled surface.
  const double lo[3] = {0, 0, 0}, hi[3] = {1, 2, 3};
  PlcBuilder b;
  box_facets(b, lo, hi);
  ASSERT_TRUE(enclosed_volume(b.mesh()).has_value());
  EXPECT_NEAR(static_cast<double>(*enclosed_volume(b.mesh())), 6.0, 1e-15);
  MeshData open = b.mesh();
  open.facets.pop_back();
  EXPECT_FALSE(enclosed_volume(open).has_value());
  MeshData doubled = b.mesh();
  doubled.facets.push_back(doubled.facets[0]);
  EXPECT_FALSE(enclosed_volume(doubled).has_value());
}

}  // namespace
}  // namespace tetmesh::test
