// Point attributes of Steiner points: interpolated from the input points along segments and in
// facet triangles, so an attribute that is a linear function of position stays that function.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <string_view>
#include <vector>
#include <map>
#include <array>

#include "random_plc_fixtures.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::test {
namespace {

double linear(const double* p) { return 1.0 + 2.0 * p[0] - 3.0 * p[1] + 0.5 * p[2]; }

struct SteinerCounts {
  long on_segments = 0, on_facets = 0, in_volume = 0;
};

// The count after `label` in the run's statistics.
long stat(const std::vector<std::string>& log, const std::string& label) {
  for (const std::string& line : log)
    if (line.find(label) != std::string::npos) return std::stol(line.substr(line.find(':') + 1));
  return -1;
}

// Gives every input point two attributes, linear(p) and 7, meshes with -p and checks every
// output point; adds the run's Steiner points to `counts`.
void check_interpolation(PlcCase c, const std::string& switches, SteinerCounts& counts) {
  MeshData& in = c.in;
  in.num_point_attributes = 2;
  in.point_attributes.clear();
  std::map<std::array<double, 3>, int> inputs;
  for (std::size_t i = 0; i < in.num_points(); ++i) {
    in.point_attributes.push_back(linear(&in.points[3 * i]));
    in.point_attributes.push_back(7.0);
    inputs[{in.points[3 * i], in.points[3 * i + 1], in.points[3 * i + 2]}] = static_cast<int>(i);
  }
  std::vector<std::string> log;
  const MeshData out =
      tetrahedralize(switches, in, [&](std::string_view line) { log.emplace_back(line); });
  counts.on_segments += stat(log, "Steiner points on segments:");
  counts.on_facets += stat(log, "Steiner points on facets:");
  counts.in_volume += stat(log, "Steiner points in the volume:");
  EXPECT_EQ(out.num_point_attributes, 2) << c.name;
  for (std::size_t i = 0; i < out.num_points(); ++i) {
    const double* p = &out.points[3 * i];
    const double* a = &out.point_attributes[2 * i];
    const bool is_input = inputs.count({p[0], p[1], p[2]}) > 0;
    const double scale = 1.0 + std::fabs(p[0]) + std::fabs(p[1]) + std::fabs(p[2]);
    EXPECT_NEAR(a[0], linear(p), 1e-9 * scale)
        << c.name << ": point " << i << (is_input ? " (input)" : " (Steiner)");
    EXPECT_NEAR(a[1], 7.0, 1e-12) << c.name << ": point " << i;
  }
}

TEST(SteinerAttributes, LinearAttributesStayLinear) {
  Random r(11);
  SteinerCounts n;
  check_interpolation(twisted_prism(6, 25), "pV", n);
  check_interpolation(twisted_prism(4, 40), "pV", n);
  check_interpolation(thin_slab(r, 0.01, 60), "pV", n);
  check_interpolation(star_polyhedron(r, 2, 0.3, 40), "pV", n);
  check_interpolation(comb(10, 0.01, 0.8), "pVM", n);
  check_interpolation(wedge_fan(5, 2.0, 1.5), "pV", n);
  check_interpolation(twisted_prism(6, 29), "pV", n);
  check_interpolation(star_polyhedron(r, 3, 0.5, 200), "pV", n);
  // The families above need Steiner points on segments; without them the test would prove
  // nothing. (They needed facet points too before the cavity recovery, recovery.h; facet
  // points are now only its fallback, and none of these families reaches it.)
  EXPECT_GT(n.on_segments, 10);
}

// -Y replaces boundary Steiner points by interior ones; those are interpolated in a tet of
// their neighbours, which keeps a linear attribute linear too (they got 0 before).
TEST(SteinerAttributes, InteriorPointsOfMinusYAreInterpolated) {
  Random r(11);
  SteinerCounts n;
  check_interpolation(twisted_prism(6, 25), "pVY", n);
  check_interpolation(twisted_prism(4, 40), "pVY", n);
  check_interpolation(star_polyhedron(r, 2, 0.3, 40), "pVY", n);
  check_interpolation(comb(10, 0.01, 0.8), "pVYY", n);
  check_interpolation(wedge_fan(5, 2.0, 1.5), "pVYY", n);
  check_interpolation(star_polyhedron(r, 3, 0.5, 200), "pVY", n);
  // Twisted prisms (Schoenhardt, Rambau) have no tetrahedralization without a Steiner point, so
  // each keeps one inside however well -Y re-fills (ears left the cases above only 2).
  for (int sides : {5, 6, 8}) check_interpolation(twisted_prism(sides, 35), "pVY", n);
  EXPECT_GE(n.in_volume, 5) << "too few interior Steiner points to test";
}

TEST(SteinerAttributes, AddedPointsKeepTheirOwnAttributes) {
  PlcCase c = twisted_prism(4, 10);
  MeshData& in = c.in;
  in.num_point_attributes = 1;
  in.point_attributes.assign(in.num_points(), 0.0);
  // The prism's centroid region: the average of its corners is inside (it is star-shaped).
  double centre[3] = {0, 0, 0};
  for (std::size_t i = 0; i < in.num_points(); ++i)
    for (int k = 0; k < 3; ++k) centre[k] += in.points[3 * i + k] / static_cast<double>(in.num_points());
  in.add_points = {centre[0], centre[1], centre[2]};
  in.num_add_point_attributes = 1;
  in.add_point_attributes = {42.5};
  const MeshData out = tetrahedralize("piQ", in);
  bool found = false;
  for (std::size_t i = 0; i < out.num_points(); ++i)
    if (out.points[3 * i] == centre[0] && out.points[3 * i + 1] == centre[1] &&
        out.points[3 * i + 2] == centre[2]) {
      found = true;
      EXPECT_EQ(out.point_attributes[i], 42.5);
    }
  EXPECT_TRUE(found) << "the added point is not in the mesh";
}

}  // namespace
}  // namespace tetmesh::test
