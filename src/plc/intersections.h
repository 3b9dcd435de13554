// Exact self-intersection test of a PLC given as the triangles of its facets (-d, and the
// up-front check every -p run makes).
//
// Two triangles of different facets may share a vertex or an edge (both corners); anything
// else they have in common — a crossing, a touching point inside one of them, a coplanar
// overlap, a vertex of one inside an edge or the interior of the other — is an intersection.
// Triangles of the same facet come from one planar triangulation and are not tested against
// each other. Found with a bounding-box tree, so n triangles take O(n log n) plus the pairs
// whose boxes overlap; every test is exact (orient3d / orient2d on the input doubles).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tetmesh::plc {

struct FacetTriangle {
  int v[3];
  int facet;  // PLC facet index
};

struct Intersection {
  int triangle_a, triangle_b;  // indices into the triangle list, triangle_a < triangle_b
  std::string what;            // "cross", "touch", "overlap" ... (one word, for messages)
};

// At most max_reports intersecting pairs (all when 0), in increasing (triangle_a, triangle_b)
// order, so the answer does not depend on the tree's layout.
std::vector<Intersection> find_intersections(const double* points, std::size_t num_points,
                                             const std::vector<FacetTriangle>& triangles,
                                             std::size_t max_reports = 0);

}  // namespace tetmesh::plc
