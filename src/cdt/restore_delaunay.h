// After recovery: constrained Lawson flips that restore the constrained Delaunay property where
// insertions had to leave an invisible tet out of their cavity (insert_vertex.cpp).
//
// A face that is not on a facet and whose opposite apex lies strictly inside the circumsphere
// is flipped: 2-3 when the two tets form a convex union, else 3-2 around the reflex edge when
// exactly three tets surround it. Marked faces and subsegments are never removed. Each flip
// strictly lowers the lifted triangulation (Joe 1989, Edelsbrunner & Shah 1996), so the loop
// ends; a budget bounds it anyway. Faces that no flip can fix are counted, not hidden: the -CC
// check then reports them.
#pragma once

#include <cstddef>
#include <vector>

#include "cdt/cdt_mesh.h"

namespace tetmesh::cdt {

struct FlipStats {
  std::size_t flips23 = 0, flips32 = 0, flips44 = 0;
  std::size_t stuck = 0;  // non-Delaunay faces seen that no flip could remove at the time
};

// segment_chains: the vertex chain of every segment (their consecutive pairs are subsegments).
// flips44: also 4-4 flips, where the two tets and an edge of their face are coplanar with the
// apexes (used after -Y's removals; plain -p keeps the 2-3 and 3-2 flips only).
// only (when given): ascending tet ids, the only tets with a face that may not be locally
// Delaunay (every other face must be). The flips then start from their faces alone, in the
// order the sweep over all tets would meet them, so the result is the same, without an
// insphere test for every face of the mesh.
// kept (when given): a flag per tet slot; only the faces of flagged tets are examined (and of
// the tets their flips make). A flip never crosses a marked face, so it stays in the part of
// the mesh it starts in: after -Y the domain alone is flipped, not the far box around it,
// which carving throws away.
FlipStats restore_delaunay(CdtMesh& mesh, const std::vector<std::vector<VertexId>>& segment_chains,
                           bool flips44 = false, const std::vector<TetId>* only = nullptr,
                           const std::vector<char>* kept = nullptr);

}  // namespace tetmesh::cdt
