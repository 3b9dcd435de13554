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

// -C under -Y (level 1) / -YY (level 2): the promise itself. No face on a facet that bounds the
// domain (a facet with a subface between a kept tet and a removed one; -YY: any facet) and no
// edge of such a facet's segments has a Steiner point as a corner. `first` names the face or
// segment, its facet (with its file:line when known) and the point's coordinates.
struct BoundarySteinerCheck {
  std::size_t faces = 0, segment_edges = 0;  // checked
  std::size_t violations = 0;                // faces and edges with a Steiner corner
  std::string first;
};

BoundarySteinerCheck check_boundary_steiner(const CdtMesh& mesh, const plc::Plc& plc,
                                            const Recovery& recovery, const Domain& domain,
                                            int level);

}  // namespace tetmesh::cdt
