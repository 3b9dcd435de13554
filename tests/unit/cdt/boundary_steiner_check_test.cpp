// cdt::check_boundary_steiner, the library's -C check of -Y / -YY: it finds the Steiner points
// plain -p puts on the boundary (naming the point, the face or segment and the facet with its
// file:line), and passes every -Y mesh (tetrahedralize with C would throw otherwise).
#include <gtest/gtest.h>

#include <string>

#include "cdt/carve_domain.h"
#include "cdt/cdt_check.h"
#include "cdt/cdt_mesh.h"
#include "cdt/recovery.h"
#include "plc/plc.h"
#include "random_plc_fixtures.h"
#include "tetmesh/error.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::test {
namespace {

// The check on the conforming mesh of plain -p (no -Y removal).
cdt::BoundarySteinerCheck check_plain(const MeshData& in, int level) {
  const plc::Plc plc = plc::build_plc(in, Options{});
  cdt::CdtMesh mesh(plc.points);
  cdt::Recovery recovery(plc, mesh, -1);
  recovery.run();
  const cdt::Domain domain = cdt::carve_domain(mesh, plc, recovery.subfaces(), 0);
  return cdt::check_boundary_steiner(mesh, plc, recovery, domain, level);
}

TEST(BoundarySteinerCheck, FindsThePointsPlainMinusPPutsOnTheBoundary) {
  PlcCase c = twisted_prism(6, 25);
  c.in.facet_sources.file = "prism.poly";
  for (std::size_t f = 0; f < c.in.facets.size(); ++f)
    c.in.facet_sources.places.push_back(100 + static_cast<long long>(f));
  const cdt::BoundarySteinerCheck r = check_plain(c.in, 1);
  EXPECT_GT(r.faces, 0u);
  ASSERT_GT(r.violations, 0u) << c.name << " needs no boundary Steiner point: the test proves nothing";
  EXPECT_NE(r.first.find("Steiner point ("), std::string::npos) << r.first;
  EXPECT_NE(r.first.find("(prism.poly:1"), std::string::npos) << r.first;  // its facet's line
}

TEST(BoundarySteinerCheck, MinusYMeshesPassIt) {
  Random r(11);
  for (const PlcCase& c : {twisted_prism(6, 25), twisted_prism(4, 40), twisted_prism(6, 29),
                           star_polyhedron(r, 2, 0.3, 40)}) {
    EXPECT_GT(check_plain(c.in, 1).violations, 0u) << c.name;
    std::vector<std::string> log;
    const LogSink sink = [&](std::string_view line) { log.emplace_back(line); };
    for (const char* s : {"pYC", "pYYC"}) {
      log.clear();
      EXPECT_NO_THROW(tetrahedralize(s, c.in, sink)) << c.name << " -" << s;
      bool reported = false;
      for (const auto& line : log)
        reported = reported || (line.rfind("Checking -Y", 0) == 0 && line.find(": ok.") != std::string::npos);
      EXPECT_TRUE(reported) << c.name << " -" << s << ": no -Y check line";
    }
  }
}

TEST(BoundarySteinerCheck, MinusYYAlsoCoversInternalFacets) {
  Random r(12);
  const PlcCase c = stacked_boxes_with_holed_internal_facet(r);
  const cdt::BoundarySteinerCheck y = check_plain(c.in, 1), yy = check_plain(c.in, 2);
  EXPECT_GT(yy.faces, y.faces) << "the internal facet is checked under -YY only";
}

}  // namespace
}  // namespace tetmesh::test
