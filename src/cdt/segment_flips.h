// Segment recovery by flips where the mesh can stay Delaunay: a subsegment a-b that the mesh
// lacks only because cospherical (or cocircular) points let the Delaunay core, whose symbolic
// perturbation breaks every tie, pick a triangulation without it.
//
// Then a and b lie on an empty sphere S, and the tets crossed by a-b have S as circumsphere
// (or, when a-b lies in a cocircular polygon, the tets on either side of it share one sphere
// through that circle): flipping among them changes nothing that the Delaunay property sees.
// Each flip is checked exactly before it is made: every new tet positive (the orientation
// given by the ring, so the new tets tile the old ones' region), no marked face and no
// subsegment removed, and every face of the new tets locally Delaunay with plain (unperturbed)
// insphere, marked faces exempt. A flip that a-b needs but that would break that is not made,
// so a segment that is not (constrained) Delaunay is left to splitting, unchanged apart from
// the Delaunay-neutral flips already made. Flips: 2-3 across a face a-b crosses, and the
// removal of an edge a-b crosses or that blocks a 2-3 flip (its ring of n tets replaced by
// 2(n - 2), fanned from one ring vertex: 3-2 and 4-4 among them; on the hull, where the ring
// holds the ghost vertex, together with a 2-2 flip of two coplanar hull faces).
#pragma once

#include <cstddef>
#include <cstdint>
#include <unordered_set>

#include "cdt/cdt_mesh.h"

namespace tetmesh::cdt {

// True when b lies exactly on the circumsphere of a real tet around a (plain insphere). On a
// Delaunay mesh that sphere is empty, so a-b is then a Delaunay edge of the unperturbed points
// (and every non-edge a-b that is one has such a tet around a).
bool cospherical_around(const CdtMesh& mesh, VertexId a, VertexId b);

struct SegmentFlipStats {
  std::size_t flips23 = 0, edge_removals = 0;
};

// Flips until a-b is an edge (true) or no allowed flip makes progress, or after max_flips
// flips (false). `subsegments`: edge_key of every subsegment (never removed).
bool flip_in_segment(CdtMesh& mesh, VertexId a, VertexId b,
                     const std::unordered_set<std::uint64_t>& subsegments, std::size_t max_flips,
                     SegmentFlipStats& stats);

}  // namespace tetmesh::cdt
