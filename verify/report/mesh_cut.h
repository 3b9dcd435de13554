// A planar cut through a tet mesh: the plane axis = position, and for every tet crossing it
// the convex polygon (triangle or quadrilateral) where the tet meets the plane.
//
// The plane is normal to a coordinate axis so the picture keeps true lengths: the polygon
// corners are the two other coordinates, (y, z) for a cut normal to x, (x, z) for y and
// (x, y) for z (the first one drawn to the right, the second one up).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "tetmesh/mesh_data.h"

namespace tetreport {

struct CutPlane {
  int axis = 2;         // 0 x, 1 y, 2 z
  double position = 0;  // the plane is {p : p[axis] == position}
};

struct CutPolygon {
  std::size_t tet = 0;                         // 0-based tet index
  std::vector<std::array<double, 2>> corners;  // 3 or 4, counter-clockwise in (u, v)
};

// The two in-plane axes (u, v) of a cut normal to `axis`.
std::array<int, 2> plane_axes(int axis);

// "x", "y=0.5", "z=-1e-3" (tetcheck --cut). Returns "" on success, else what is wrong;
// without "=POS" *has_position is false and the position is left to choose_cut.
std::string parse_cut(const std::string& text, CutPlane* plane, bool* has_position);

// The bounding box of the points used by tets with existing corners: lo[3], hi[3].
// Returns false when there is none.
bool used_bounding_box(const tetmesh::MeshData& mesh, double lo[3], double hi[3]);

// The default plane: normal to the axis of the box's smallest extent (the largest picture),
// through the box centre; or, given a tet to show (4 corner pointers, e.g. a failing tet),
// through its centroid and normal to the thinnest axis along which the tet has some extent
// (a plane containing a flat tet would only touch it).
CutPlane choose_cut(const double lo[3], const double hi[3], const double* const* tet = nullptr);

// Every tet with existing corners that crosses the plane, in tet order. A tet only touching
// it (a vertex, an edge or a face lying in the plane) gives no polygon.
std::vector<CutPolygon> cut_mesh(const tetmesh::MeshData& mesh, const CutPlane& plane);

}  // namespace tetreport
