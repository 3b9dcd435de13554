// Point attributes of Steiner points on facets (output/steiner_attributes.cpp), at the level
// that still makes such points. Since facets are recovered by cavity retriangulation, a facet
// Steiner point is only the fallback when a cavity gives up, and no input found so far reaches
// it through tetrahedralize() (-i points on a facet are left out, -Y/-YY's points are interior):
// the conforming recovery (Recovery::set_cavity_recovery(false)) still makes hundreds of them.
// The expected values are the barycentric interpolation in the facet's triangle, computed here
// from the input points alone in long double, for attributes that are not linear in position
// (so the wrong triangle or wrong weights would show).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <vector>

#include "cdt/cdt_mesh.h"
#include "cdt/recovery.h"
#include "output/steiner_attributes.h"
#include "plc_fixtures.h"
#include "tetmesh/mesh_data.h"

namespace tetmesh::cdt {
namespace {

// The 6-point twisted prism of corpora/regressions/twisted-prism-steiner-blowup.poly.gz (all
// facets triangles, so the triangle holding a facet point is the facet itself).
plc::Plc twisted_prism() {
  const std::vector<double> pts = {7, 5, 2.5, 2, 6.5, 0.5, 2.5, 0, 2.5,
                                   7, 5, 7,   1, 4.5, 7,   7.5, 1, 8.5};
  return test::make_plc(pts, {{0, 2, 1}, {3, 4, 5}, {0, 1, 4}, {0, 4, 3},
                              {1, 2, 5}, {1, 5, 4}, {2, 0, 3}, {2, 3, 5}});
}

using Real = long double;

// Barycentric weights of p in triangle abc, from areas along the triangle's normal (no
// projection, unlike the code under test).
void weights(const double* p, const double* a, const double* b, const double* c, Real w[3]) {
  auto cross_dot = [](const double* o, const double* u, const double* v, const Real n[3]) {
    Real x[3], y[3];
    for (int k = 0; k < 3; ++k) x[k] = Real(u[k]) - o[k], y[k] = Real(v[k]) - o[k];
    const Real c[3] = {x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]};
    return c[0] * n[0] + c[1] * n[1] + c[2] * n[2];
  };
  Real u[3], v[3];
  for (int k = 0; k < 3; ++k) u[k] = Real(b[k]) - a[k], v[k] = Real(c[k]) - a[k];
  const Real n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const Real total = n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
  w[0] = cross_dot(p, b, c, n) / total;
  w[1] = cross_dot(a, p, c, n) / total;
  w[2] = cross_dot(a, b, p, n) / total;
}

// Two attributes per input vertex that no plane interpolates: v^2 + 1 and (v odd ? -3 : 5) + x.
std::vector<double> input_attributes(const plc::Plc& plc) {
  std::vector<double> a;
  for (std::size_t v = 0; v < plc.points.size() / 3; ++v) {
    a.push_back(static_cast<double>(v * v + 1));
    a.push_back((v % 2 ? -3.0 : 5.0) + plc.points[3 * v]);
  }
  return a;
}

TEST(FacetPointAttributes, BarycentricInTheFacetTriangle) {
  const plc::Plc plc = twisted_prism();
  CdtMesh mesh(plc.points);
  Recovery recovery(plc, mesh, -1);
  recovery.set_cavity_recovery(false);
  recovery.run();
  ASSERT_GT(recovery.stats().steiner_on_facets, 10u) << "no facet points to test";

  constexpr std::size_t na = 2;
  const std::vector<double> in_attrs = input_attributes(plc);
  const MeshData in;  // no -i points
  const std::vector<double> out = output::steiner_point_attributes(plc, mesh, in, na, in_attrs);
  ASSERT_EQ(out.size(), na * mesh.num_points());

  std::size_t on_facets = 0, on_segments = 0;
  for (std::size_t i = 0; i < na * mesh.num_input_points(); ++i)
    EXPECT_EQ(out[i], in_attrs[i]) << "input vertex " << i / na << " changed";
  for (std::size_t v = mesh.num_input_points(); v < mesh.num_points(); ++v) {
    const VertexId id = static_cast<VertexId>(v);
    const double* p = mesh.point(id);
    Real expected[na] = {0, 0};
    if (mesh.kind(id) == PointKind::OnFacet) {
      const std::vector<int>& tri = plc.facets[static_cast<std::size_t>(mesh.owner(id))].polygons[0];
      ASSERT_EQ(tri.size(), 3u);
      Real w[3];
      weights(p, plc.point(tri[0]), plc.point(tri[1]), plc.point(tri[2]), w);
      for (int c = 0; c < 3; ++c) {
        EXPECT_GE(w[c], -1e-12L) << "facet point " << v << " outside its facet";
        for (std::size_t k = 0; k < na; ++k)
          expected[k] += w[c] * in_attrs[na * static_cast<std::size_t>(tri[static_cast<std::size_t>(c)]) + k];
      }
      ++on_facets;
    } else if (mesh.kind(id) == PointKind::OnSegment) {
      const plc::Segment& s = plc.segments[static_cast<std::size_t>(mesh.owner(id))];
      const double *a = plc.point(s.a), *b = plc.point(s.b);
      Real along = 0, length = 0;
      for (int k = 0; k < 3; ++k) {
        along += (Real(p[k]) - a[k]) * (Real(b[k]) - a[k]);
        length += (Real(b[k]) - a[k]) * (Real(b[k]) - a[k]);
      }
      const Real t = along / length;
      for (std::size_t k = 0; k < na; ++k)
        expected[k] = (1 - t) * in_attrs[na * static_cast<std::size_t>(s.a) + k] +
                      t * in_attrs[na * static_cast<std::size_t>(s.b) + k];
      ++on_segments;
    } else {
      continue;
    }
    for (std::size_t k = 0; k < na; ++k)
      EXPECT_NEAR(out[na * v + k], static_cast<double>(expected[k]), 1e-9 * (1 + std::fabs(static_cast<double>(expected[k]))))
          << (mesh.kind(id) == PointKind::OnFacet ? "facet" : "segment") << " point " << v
          << " attribute " << k;
  }
  EXPECT_EQ(on_facets, recovery.stats().steiner_on_facets);
  EXPECT_GT(on_segments, 0u);
}

}  // namespace
}  // namespace tetmesh::cdt
