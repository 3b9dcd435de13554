// Bowyer-Watson insertion on two cores: space is cut in two parts along the Hilbert curve, and
// two inserters in owned mode (insert.h) insert the points of their own part at the same time.
// A point whose walk or cavity reaches a tet of the other part (near the cut, or outside the
// hull) is deferred. The BRIO rounds run one after the other, and the cut alternates between
// the curve's middle and its quarters, so the coarse tets that straddled one round's cut lie
// inside a part in the next one: the points deferred in a round are retried first in the next,
// two extra rounds retry the last round's, and those left then are inserted by one inserter. The
// Delaunay tetrahedralization with symbolic perturbation is unique, so the tets are those of the
// sequential build. Read for ideas: Marot, Pellerin, Remacle, "One machine, one minute, three
// billion tetrahedra" (IJNME 2019).
//
// Determinism. Within a round neither part can delete or create a tet with corners of both
// parts, so those mixed tets stay as they were at the round's start, and a part reads nothing
// but its own tets and mixed ones. What a part does (which points it defers, which slots it
// uses: its own chunks and free list) therefore does not depend on the other part's progress,
// and the mesh, slot for slot, is the same run after run; run on one thread, one part after
// the other, it is the same again.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "delaunay/tet_mesh.h"
#include "report/progress.h"

namespace tetmesh::delaunay {

struct TwoPartJob {
  std::size_t begin = 0, end = 0;  // vertices [begin, end) go in, in increasing order
  // Bit c of part[v]: the part (0 or 1) of vertex v under cut c (rounds alternate c = 0, 1).
  const std::uint8_t* part = nullptr;
  std::vector<std::size_t> rounds;  // BRIO round starts; those in [begin, end) split the work
  TetId seed = -1;                  // any live real tet
  std::uint32_t* stamps = nullptr;  // shared stamp array, entries below 2^30 or 0
  std::size_t chunks_per_part = 0;  // a part needing more defers the rest of its points
  unsigned threads = 2;             // 1: the parts one after the other (same result)
  // Noted (never thrown) from the calling thread; a cancellation stops both parts and is
  // thrown once they have joined.
  report::Progress* progress = nullptr;
};

// Stamp array entries a job needs (for mesh.first_free_chunk() at the start).
std::size_t two_part_stamp_capacity(const TetMesh& mesh, std::size_t chunks_per_part);

struct TwoPartResult {
  std::vector<VertexId> deferred;  // left after the last round, in increasing order
  TetId last = -1;                 // a live real tet (a walk start for the deferred points)
  std::size_t large_cavities = 0;
};

// Inserts the job's vertices with two threads; duplicate_of[v] (indexed by vertex) is set for
// every vertex found to coincide with an earlier one. Rethrows an inserter's Error.
TwoPartResult insert_two_parts(TetMesh& mesh, const TwoPartJob& job,
                               std::vector<VertexId>& duplicate_of);

}  // namespace tetmesh::delaunay
