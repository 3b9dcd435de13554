// -CC in the library for a PLC mesh: the constrained Delaunay property, checked exactly on the
// tetrahedralization itself. Every face between two kept tets that is not on a facet must be
// locally Delaunay: the apex across it not strictly inside the tet's circumsphere (plain exact
// insphere, so cospherical apexes pass). With every subface recovered, local Delaunay of those
// faces is the constrained Delaunay property (Shewchuk 2002, constrained Delaunay lemma).
#pragma once

#include <cstddef>
#include <string>

#include "cdt/carve_domain.h"
#include "cdt/cdt_mesh.h"

namespace tetmesh::cdt {

struct CdtCheck {
  std::size_t checked_faces = 0;
  std::size_t violations = 0;
  std::string first;  // the first violation, in words; empty when none
};

CdtCheck check_constrained_delaunay(const CdtMesh& mesh, const Domain& domain);

}  // namespace tetmesh::cdt
