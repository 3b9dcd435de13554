// -Y and -YY: no Steiner points on the PLC's boundary (-Y: on the facets and segments that
// bound the domain; -YY: on every facet and segment), manual 3.2.8.
//
// Boundary recovery (recovery.h) first makes the mesh conform by splitting segments and facets;
// each Steiner point it put on a protected facet or segment is then taken out again
// (remove_boundary_vertex.h), which may add interior Steiner points instead. A point that
// cannot be removed is an error naming its facet or segment: the mesh would not keep the
// boundary it was asked to keep.
#pragma once

#include <cstddef>

#include "cdt/carve_domain.h"
#include "cdt/cdt_mesh.h"
#include "cdt/recovery.h"
#include "plc/plc.h"

namespace tetmesh::cdt {

struct SuppressStats {
  std::size_t from_segments = 0, from_facets = 0;  // Steiner points removed
  std::size_t volume_points = 0;                   // interior Steiner points added instead
};

// level: 1 (-Y) or 2 (-YY). `domain`: the carving of the conforming mesh, which tells which
// facets bound the domain. Throws Error{Infeasible} when a protected point cannot be removed.
SuppressStats suppress_boundary_steiner(CdtMesh& mesh, const plc::Plc& plc, Recovery& recovery,
                                        const Domain& domain, int level);

}  // namespace tetmesh::cdt
