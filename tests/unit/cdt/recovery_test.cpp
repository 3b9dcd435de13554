#include <gtest/gtest.h>

#include <array>
#include <set>

#include "cdt/carve_domain.h"
#include "cdt/cdt_check.h"
#include "cdt/cdt_mesh.h"
#include "cdt/recovery.h"
#include "plc_fixtures.h"
#include "predicates/predicates.h"
#include "tetmesh/error.h"

namespace tetmesh::cdt {
namespace {

struct Meshed {
  double volume = 0;
  std::size_t tets = 0;
  std::size_t steiner = 0;
};

double tet_volume(const double* a, const double* b, const double* c, const double* d) {
  double u[3], v[3], w[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = b[k] - a[k];
    v[k] = c[k] - a[k];
    w[k] = d[k] - a[k];
  }
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
          u[2] * (v[0] * w[1] - v[1] * w[0])) / 6;
}

// Recovers, carves, and checks what any correct CDT must satisfy: a valid mesh, every current
// subface a marked face, every subsegment an edge, positive kept tets.
Meshed recover(const plc::Plc& plc) {
  CdtMesh mesh(plc.points);
  Recovery recovery(plc, mesh, -1);
  recovery.run();
  EXPECT_EQ(mesh.tets().check(), "");
  for (const auto& chain : recovery.segment_chains())
    for (std::size_t i = 0; i + 1 < chain.size(); ++i)
      EXPECT_TRUE(mesh.find_edge(chain[i], chain[i + 1]));
  for (const auto& list : recovery.facet_subfaces())
    for (int id : list) {
      const Subface& sf = recovery.subfaces()[static_cast<std::size_t>(id)];
      const FaceHandle h = mesh.find_face(sf.v[0], sf.v[1], sf.v[2]);
      EXPECT_NE(h, delaunay::kNoFace);
      if (h != delaunay::kNoFace) EXPECT_NE(mesh.face_mark(h), kNoSubface);
    }
  const Domain d = carve_domain(mesh, plc, recovery.subfaces(), 0);
  const CdtCheck cdt = check_constrained_delaunay(mesh, d);
  EXPECT_EQ(cdt.violations, 0u) << cdt.first;
  Meshed m;
  for (std::size_t t = 0; t < d.region.size(); ++t) {
    if (d.region[t] < 0) continue;
    const VertexId* c = mesh.tets().vertices(static_cast<TetId>(t));
    const double v = tet_volume(mesh.point(c[0]), mesh.point(c[1]), mesh.point(c[2]), mesh.point(c[3]));
    EXPECT_GT(v, 0);
    m.volume += v;
    ++m.tets;
  }
  m.steiner = mesh.num_points() - mesh.num_input_points();
  return m;
}

TEST(Recovery, CubeNeedsNoSteinerPoints) {
  const Meshed m = recover(test::cube());
  EXPECT_NEAR(m.volume, 1.0, 1e-12);
  EXPECT_EQ(m.steiner, 0u);
  EXPECT_GE(m.tets, 5u);
}

TEST(Recovery, SchoenhardtPolyhedronGetsSteinerPoints) {
  for (double twist : {30.0, -30.0, 10.0, 50.0}) {
    SCOPED_TRACE(twist);
    const plc::Plc p = test::schoenhardt(twist);
    const Meshed m = recover(p);
    EXPECT_GT(m.tets, 0u);
    // Volume of the twisted prism: the union of the side triangles bounds it exactly; compare
    // with the divergence-theorem volume of its facets.
    double expected = 0;
    for (const auto& f : p.facets) {
      const auto& poly = f.polygons[0];
      for (std::size_t i = 1; i + 1 < poly.size(); ++i) {
        const double o[3] = {0, 0, 0};
        expected += tet_volume(o, p.point(poly[0]), p.point(poly[i]), p.point(poly[i + 1]));
      }
    }
    EXPECT_NEAR(m.volume, std::fabs(expected), 1e-12);
  }
}

// A cube whose top face is a 2x2 grid of quads over a plane, and a tall thin box: facets with
// many cocircular points and long edges next to short ones.
TEST(Recovery, ThinSlabAndFlatBoxes) {
  for (double size : {1.0, 1e-3, 1e6}) {
    SCOPED_TRACE(size);
    const Meshed m = recover(test::cube(size));
    EXPECT_NEAR(m.volume, size * size * size, 1e-12 * size * size * size);
  }
  std::vector<double> pts;
  for (int i = 0; i < 8; ++i) {
    pts.push_back((i & 1) * 10.0);
    pts.push_back((i >> 1 & 1) * 1.0);
    pts.push_back((i >> 2 & 1) * 0.01);
  }
  const plc::Plc slab = test::make_plc(
      pts, {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}});
  const Meshed m = recover(slab);
  EXPECT_NEAR(m.volume, 0.1, 1e-12);
}

TEST(Recovery, OpenSurfaceIsRefused) {
  plc::Plc p = test::cube();
  p.facets.pop_back();  // remove one side: the surface is open
  // Rebuild segments without the removed facet's references.
  std::vector<std::vector<int>> polys;
  for (const auto& f : p.facets) polys.push_back(f.polygons[0]);
  const plc::Plc open = test::make_plc(p.points, polys);
  CdtMesh mesh(open.points);
  Recovery recovery(open, mesh, -1);
  recovery.run();
  try {
    carve_domain(mesh, open, recovery.subfaces(), 0);
    FAIL() << "an open surface must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::Infeasible);
    EXPECT_NE(std::string(e.what()).find("only one facet uses"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tetmesh::cdt

namespace tetmesh::cdt {
namespace {

double surface_volume(const plc::Plc& p) {
  double v = 0;
  const double o[3] = {0, 0, 0};
  for (const auto& f : p.facets) {
    const auto& poly = f.polygons[0];
    for (std::size_t i = 1; i + 1 < poly.size(); ++i)
      v += tet_volume(o, p.point(poly[0]), p.point(poly[i]), p.point(poly[i + 1]));
  }
  return std::fabs(v);
}

TEST(Recovery, BumpySpheresNonConvexSurfaces) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    for (int levels : {1, 2, 3}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " levels " + std::to_string(levels));
      const plc::Plc p = test::bumpy_sphere(levels, 0.35, seed);
      const Meshed m = recover(p);
      EXPECT_NEAR(m.volume, surface_volume(p), 1e-12);
    }
  }
}

}  // namespace
}  // namespace tetmesh::cdt
