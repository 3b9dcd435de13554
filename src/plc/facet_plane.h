// A facet's plane: three of its vertices spanning it, and how far the others are from it
// (manual 3.2.7: four points are coplanar within -T when v / l^3 < T, v the volume and l the
// average edge length of their tetrahedron). The one definition of the -T rule: build_plc
// applies it, and tetcheck --tolerance (verify/) accepts what it accepts.
#pragma once

#include <array>
#include <vector>

namespace tetmesh::plc {

struct FacetPlane {
  std::array<int, 3> plane{};  // three non-collinear vertices
  int drop_axis = 2;           // projection axis (largest normal component, exactly nonzero)
};

// The vertex list the rule is applied to for a facet of these polygons (point indices): its
// first corner first, then every other corner once, in increasing order.
std::vector<int> facet_vertices(const std::vector<std::vector<int>>& polygons);

// Picks a well-shaped triple among the (distinct) vertices: the first, the farthest from it,
// and the one farthest from their line, checked exactly (any non-collinear triple when the
// floating-point choice is exactly collinear). False when all vertices are collinear.
bool find_facet_plane(const std::vector<double>& points, const std::vector<int>& vertices,
                      FacetPlane& plane);

struct Flatness {
  bool exact = true;       // every vertex exactly on the plane
  int worst_vertex = -1;   // the vertex farthest off it, by v / l^3
  double worst_ratio = 0;  // its v / l^3
};

// v / l^3 of tetrahedron (a, b, c, d); 0 when d is exactly on the plane abc (exact test).
// Rounded: compared with the user's tolerance only.
double flatness_ratio(const double* a, const double* b, const double* c, const double* d);

Flatness facet_flatness(const std::vector<double>& points, const std::vector<int>& vertices,
                        const FacetPlane& plane);

}  // namespace tetmesh::plc
