// Exact classification of how two non-degenerate triangles in 3D meet.
//
// Vertices with equal ids are the same point and may be shared: a common vertex or a common
// edge (both its corners shared) is no contact. Anything else the closed triangles have in
// common is, classified as
//   Cross    the triangles are not coplanar and an edge of one passes through the interior of
//            the other (their interiors cross);
//   Overlap  coplanar triangles whose interiors overlap (three shared corners included);
//   Touch    any other contact: a vertex of one on the other, edges crossing or overlapping,
//            coplanar triangles meeting along their boundaries only.
// Every decision is orient3d / orient2d on the given doubles (no tolerance). Precondition:
// neither triangle is degenerate (three collinear corners).
#pragma once

namespace tetmesh::plc {

enum class TriangleContact { None, Touch, Cross, Overlap };

const char* to_string(TriangleContact contact);  // "none", "touch", "cross", "overlap"

TriangleContact triangle_contact(const double* const p[3], const int p_ids[3],
                                 const double* const q[3], const int q_ids[3]);

}  // namespace tetmesh::plc
