// The unconstrained Delaunay triangulation of a facet's 2D vertices, the first phase of
// triangulate_2d.
//
// Bowyer-Watson insertion (Bowyer 1981, Watson 1981) into a TriMesh2d with ghost triangles:
// the cavity of p is every triangle whose open circumdisk contains p, grown from the triangle
// holding p; a ghost triangle joins when p is strictly beyond its hull edge, or on that edge's
// line strictly inside the edge (then p is inside the circumdisk of the real triangle behind
// it). Cocircular points never join a cavity, so every cavity is star-shaped around p and the
// result is a valid Delaunay triangulation, with some choice of diagonals for cocircular sets.
// Points come in BRIO + Hilbert order (delaunay/spatial_sort.h) and each walk starts at the
// last new triangle, so n points take O(n log n) in practice.
#pragma once

#include <cstdint>
#include <vector>

#include "plc/triangulate_2d_mesh.h"

namespace tetmesh::plc::cdt2d {

// Inserts every vertex of `mesh` (which must be empty), in `order` (a permutation of the
// vertex ids). Returns false, leaving the mesh empty, when all vertices are collinear (fewer
// than 3 included). Throws Error{Input} naming two vertices that coincide.
bool build_delaunay_2d(TriMesh2d& mesh, const std::vector<std::uint32_t>& order);

// Remembering stochastic visibility walk (Devillers, Pion, Teillaud 2002) from the real
// triangle `start`: returns a real triangle whose closure contains p, or a ghost triangle
// whose hull edge has p strictly beyond it. The random choice of the first edge tested makes
// it terminate in any triangulation, Delaunay or not. `rng` is any nonzero state, advanced.
int locate_2d(const TriMesh2d& mesh, const double* p, int start, std::uint32_t& rng);

// p lies strictly between u and v, given that the three are collinear and u != v (exact:
// compares coordinates along an axis on which u and v differ).
bool strictly_between(const double* u, const double* v, const double* p);

}  // namespace tetmesh::plc::cdt2d
