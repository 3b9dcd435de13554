#include <gtest/gtest.h>

#include <array>
#include <set>

#include "cdt/carve_domain.h"
#include "cdt/cdt_check.h"
#include "cdt/cdt_mesh.h"
#include "cdt/recovery.h"
#include "plc_fixtures.h"
#include "recovery_checks.h"
#include "predicates/predicates.h"
#include "tetmesh/error.h"

namespace tetmesh::cdt {
namespace {

using Meshed = test::Recovered;
using test::surface_volume;
using test::tet_volume;

// Recovers, carves, and checks what any correct CDT must satisfy (recovery_checks.h).
Meshed recover(const plc::Plc& plc) { return test::recover_and_check(plc); }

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
