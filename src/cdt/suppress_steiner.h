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
#include <map>
#include <vector>

#include "cdt/carve_domain.h"
#include "cdt/cdt_mesh.h"
#include "cdt/recovery.h"
#include "plc/plc.h"

namespace tetmesh::cdt {

struct SuppressStats {
  std::size_t from_segments = 0, from_facets = 0;  // Steiner points removed
  std::size_t volume_points = 0;                   // interior Steiner points added instead
  std::size_t volume_removed = 0;                  // of those, taken out again afterwards
  std::size_t first_added = 0;                     // mesh vertex id of the first of them
};

// What remove_added_interior_points() remembers between its calls: the star each point it
// kept had when its removal failed (tets and corners in visiting order). The removal depends on
// nothing else, so the same star would fail again and is not tried.
struct InteriorRetries {
  std::map<VertexId, std::vector<VertexId>> failed_star;
};

// level: 1 (-Y) or 2 (-YY). `domain`: the carving of the conforming mesh, which tells which
// facets bound the domain. Throws Error{Infeasible} when a protected point cannot be removed.
SuppressStats suppress_boundary_steiner(CdtMesh& mesh, const plc::Plc& plc, Recovery& recovery,
                                        const Domain& domain, int level,
                                        InteriorRetries* retries = nullptr);

// Takes out the interior Steiner points from vertex id `first` on that -Y added, wherever one
// corner of a point's star sees the whole star after peeling up to kInteriorEars ears
// (remove_interior_vertex); returns how many. domain_only: only those inside the domain (the
// others go with the far box when the mesh is carved).
// suppress_boundary_steiner() ends with it; run it again after flips, which change the stars.
std::size_t remove_added_interior_points(CdtMesh& mesh, const plc::Plc& plc, Recovery& recovery,
                                         std::size_t first, InteriorRetries* retries = nullptr,
                                         bool domain_only = false);

// A flag per tet slot: the tet is in the domain (carve_domain without attributes), for
// restore_delaunay's `kept` after the removals.
std::vector<char> domain_tets(const CdtMesh& mesh, const plc::Plc& plc, const Recovery& recovery);

// Ears per interior point's star: more than a boundary point's default (kDefaultEars), which is
// tried for each of its sectors and each triangulation of its fans; an interior point has one
// star, and taking it out is worth more peeling (over the 140 corpus files interior Steiner points
// 259 -> 94 with 64 instead of 8).
constexpr int kInteriorEars = 64;

}  // namespace tetmesh::cdt
