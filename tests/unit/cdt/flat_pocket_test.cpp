// -Y's flat pockets (cdt/fill_polyhedron.h): a part of a removed Steiner point's star where
// faces almost coincide, so that no corner sees the whole part. The polyhedron below is one such
// part from corpora anchor.off (the star of a segment Steiner point, between two facets, after
// their fans were re-triangulated): 8 corners, 12 faces. Ears peeled off first leave a part that
// one corner sees. (Before ears, anchor.off was refused: its last segment point's parts had no
// corner cone and no new point that saw them whole.)
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "cdt/cdt_mesh.h"
#include "cdt/fill_polyhedron.h"
#include "flat_pocket_data.h"
#include "plc_properties.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::test {
namespace {

using cdt::FillTet;
using cdt::FillTri;


std::vector<double> pocket_points() {
  std::vector<double> xyz;
  for (const auto& p : kFlatPocketPoints) xyz.insert(xyz.end(), p, p + 3);
  return xyz;
}

std::vector<FillTri> pocket_faces() {
  std::vector<FillTri> faces;
  for (const auto& f : kFlatPocketFaces) faces.push_back({f[0], f[1], f[2]});
  return faces;
}

double six_volume(const double* a, const double* b, const double* c, const double* d) {
  double u[3], v[3], w[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = b[k] - a[k];
    v[k] = c[k] - a[k];
    w[k] = d[k] - a[k];
  }
  return std::fabs(u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
                   u[2] * (v[0] * w[1] - v[1] * w[0]));
}

TEST(KeepBoundary, FlatPocketIsFilledByEarsWhereNoCornerConeFits) {
  const cdt::CdtMesh mesh(pocket_points());
  const std::vector<FillTri> faces = pocket_faces();
  // A closed surface: every directed edge once, its reverse once.
  std::map<std::pair<int, int>, int> directed;
  for (const FillTri& f : faces)
    for (int k = 0; k < 3; ++k) ++directed[{f[static_cast<std::size_t>(k)], f[static_cast<std::size_t>((k + 1) % 3)]}];
  for (const auto& [e, n] : directed) {
    EXPECT_EQ(n, 1);
    EXPECT_EQ(directed.count({e.second, e.first}), 1u);
  }
  std::vector<FillTet> cone;
  EXPECT_FALSE(cdt::fill_by_corner_cone(mesh, faces, cone)) << "not a pocket any more";

  std::vector<FillTet> tets;
  ASSERT_TRUE(cdt::fill_by_ears_and_cone(mesh, faces, 8, tets));
  // Positive tets whose faces pair up inside and cover the polyhedron's faces exactly once.
  std::map<std::array<int, 3>, int> open;  // sorted face -> +1 per tet, -1 per boundary face
  double volume = 0;
  auto key = [](std::array<int, 3> f) {
    std::sort(f.begin(), f.end());
    return f;
  };
  for (const FillTet& t : tets) {
    EXPECT_GT(delaunay::positive_orient(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]),
                                        mesh.point(t[3])),
              0);
    volume += six_volume(mesh.point(t[0]), mesh.point(t[1]), mesh.point(t[2]), mesh.point(t[3])) / 6;
    for (int skip = 0; skip < 4; ++skip) {
      std::array<int, 3> f;
      int n = 0;
      for (int c = 0; c < 4; ++c)
        if (c != skip) f[static_cast<std::size_t>(n++)] = t[static_cast<std::size_t>(c)];
      ++open[key(f)];
    }
  }
  for (const FillTri& f : faces) --open[key({f[0], f[1], f[2]})];
  for (const auto& [f, n] : open)
    EXPECT_TRUE(n == 0 || n == 2) << "face " << f[0] << "-" << f[1] << "-" << f[2] << ": " << n;
  // The polyhedron's volume by the divergence theorem (its faces face inwards).
  double enclosed = 0;
  for (const FillTri& f : faces) {
    const double *a = mesh.point(f[0]), *b = mesh.point(f[1]), *c = mesh.point(f[2]);
    const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                       a[2] * (b[0] * c[1] - b[1] * c[0]);
    enclosed += det / 6;
  }
  EXPECT_NEAR(volume, std::fabs(enclosed), 1e-12 * volume);
}

// The same polyhedron as a PLC of 12 triangles: it meshes under -Y and -YY.
TEST(KeepBoundary, FlatPocketAsAPlcMeshesWithMinusY) {
  MeshData in;
  in.points = pocket_points();
  for (const auto& f : kFlatPocketFaces) {
    Facet facet;
    facet.polygons.push_back({f[0], f[1], f[2]});
    in.facets.push_back(facet);
    in.facet_markers.push_back(static_cast<int>(in.facet_markers.size()) + 1);
  }
  const Expected e = expected_from_plc(in);
  for (const char* s : {"pQ", "pQY", "pQYY"}) {
    const MeshData out = tetrahedralize(s, in);
    const std::vector<std::string> problems = check_plc_mesh(in, out, e);
    EXPECT_TRUE(problems.empty()) << s << ": " << (problems.empty() ? "" : problems[0]);
  }
}

}  // namespace
}  // namespace tetmesh::test
