// Point location by a remembering stochastic visibility walk (Devillers, Pion, Teillaud,
// "Walking in a triangulation", 2002): from the current tet, cross any face whose plane
// separates it from p, skipping the face just entered through, and start the face tests at a
// pseudo-random corner. The random start breaks the cycles a fixed face order can fall into on
// degenerate (cospherical, grid) inputs; the generator is seeded, so runs are reproducible.
#pragma once

#include <cstdint>

#include "delaunay/tet_mesh.h"

namespace tetmesh::delaunay {

// Starting at the real tet `start`, returns either a real tet whose closure contains p, or a
// ghost tet whose hull face has p strictly beyond it (p is outside the convex hull).
// `rng` is the walk's generator state (any nonzero value), advanced by the call.
TetId locate(const TetMesh& mesh, const double* p, TetId start, std::uint32_t& rng);

// The same walk restricted to the tets of one part (see Ownership in insert.h: real vertices v
// with part[v] & mask == me, and the ghost): returns what locate() would, a real tet of the
// part or a ghost tet of the part, or -1 as soon as the walk would leave the part (including
// a start that is not a real tet of it). Reads only tets of the part and their neighbours,
// which the other part never changes.
TetId locate_owned(const TetMesh& mesh, const double* p, TetId start, std::uint32_t& rng,
                   const std::uint8_t* part, std::uint8_t mask, std::uint8_t me);

}  // namespace tetmesh::delaunay
