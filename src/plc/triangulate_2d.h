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
std::vector<int> triangulate_2d(const Graph2d& graph);

}  // namespace tetmesh::plc
