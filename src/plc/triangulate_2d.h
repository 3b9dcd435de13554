// Constrained Delaunay triangulation of a planar straight-line graph in 2D, restricted to the
// region its constraint edges bound (as Triangle's -p does): the triangulation of a facet.
//
// Every decision uses exact predicates (orient2d, incircle) on the given doubles; callers get
// 2D points by dropping one coordinate of coplanar 3D points, which is exact.
#pragma once

#include <vector>

namespace tetmesh::plc {

struct Graph2d {
  std::vector<double> xy;     // 2 per vertex; vertices must be distinct
  std::vector<int> edges;     // 2 per constraint edge (vertex indices)
  std::vector<double> holes;  // 2 per hole point
};

// Triangles (3 vertex indices each, counterclockwise) of the constrained Delaunay
// triangulation of all vertices and constraint edges, minus the triangles reachable from
// outside the convex hull without crossing a constraint edge and those reachable from a hole
// point. A vertex lying exactly inside a constraint edge splits that edge. Cocircular vertices
// get some valid Delaunay choice. Vertices outside the remaining region are simply unused.
// Throws Error{Infeasible} when two constraint edges cross, naming both (vertex indices).
//
// Details (implementation: triangulate_2d.cpp and the triangulate_2d_*.h it names):
//  * all vertices collinear, or fewer than 3: returns no triangles;
//  * nothing is kept unless constraint edges enclose it (no edges: no triangles);
//  * a hole point outside the convex hull or exactly on a vertex is ignored; one exactly
//    inside an edge removes the triangle left of the edge directed from its lower to its higher
//    vertex index (the only triangle on a hull edge) and what that triangle reaches;
//  * duplicate and overlapping constraint edges are fine; they are unions of the same pieces;
//  * throws Error{Input} for an odd-sized array, a non-finite coordinate, an edge naming a
//    vertex out of range or the same vertex twice, and two vertices that coincide
//    ("vertices 3 and 8 coincide");
//  * n vertices take O(n log n) in practice (BRIO + Hilbert insertion order, walks).
std::vector<int> triangulate_2d(const Graph2d& graph);

}  // namespace tetmesh::plc
