// The region a facet's constraint edges bound: the last phase of triangulate_2d.
//
// A flood fill that never crosses a marked (constraint) edge removes every triangle reachable
// from outside the convex hull (through unmarked hull edges) and every triangle reachable from
// a hole point's triangle. Where a hole point lands:
//  * outside the convex hull: ignored;
//  * inside a triangle: that triangle;
//  * inside an edge: the triangle to the left of the edge directed from its lower to its higher
//    vertex id (the only triangle when the edge is on the hull). Only a constraint edge makes
//    the choice matter: the fill crosses any other edge anyway;
//  * exactly on a vertex: ignored (it names no region).
#pragma once

#include <vector>

#include "plc/triangulate_2d_mesh.h"

namespace tetmesh::plc::cdt2d {

// keep[t] is true for the live real triangles that remain (indexed by slot).
std::vector<bool> facet_triangles(const TriMesh2d& mesh, const std::vector<double>& holes);

}  // namespace tetmesh::plc::cdt2d
