// A facet planar only within -T becomes the triangles of its triangulation, each exactly
// planar (a facet of its own with the facet's marker and input number).
//
// The facet's polygons, holes, isolated points and segments are triangulated together:
// triangulate_2d (a constrained Delaunay triangulation) of the facet's graph in the projection
// along its drop axis (the largest component of the normal of its plane triple), so every
// polygon edge and segment is a union of triangle edges and every isolated point inside the
// polygons a triangle corner. Projection is exact, so the triangles never overlap in it, and
// lifted to their 3D corners they form a surface without self-intersection. Not ear clipping:
// an ear cut at a corner of nearly 180 degrees is a needle whose long edge, a constraint,
// passes almost through that corner, and conforming recovery then adds thousands of Steiner
// points there (mpi.off with -T1e-6 ran past the -S budget).
// A point left outside every polygon is no longer part of the facet (a loose point).
#pragma once

#include <string>
#include <vector>

#include "plc/merge_points.h"
#include "plc/plc.h"
#include "tetmesh/mesh_data.h"

namespace tetmesh::plc {

// `plc` holds the points (3 per vertex); `facet` has been checked (polygons, plane, simplicity
// of each polygon) and found planar only within the tolerance, `why` saying by how much.
// Appends the triangles to `out`. Throws Error{Input}, naming the facet and the points, when
// the facet cannot be cut so: its polygons cross or overlap in the projection, a point lies
// on a polygon edge in the projection but not in space, or a polygon edge or segment is left
// outside the triangles (in a hole or outside every polygon).
void replace_by_triangles(const Plc& plc, const PlcFacet& facet, const MergedPoints& merged,
                          const std::string& why, std::vector<PlcFacet>& out);

// The input facets (0-based) that `plc` has cut into triangles, in order.
std::vector<int> cut_facets(const Plc& plc);

// `in` with every facet that build_plc cut replaced by its triangles (as input point numbers,
// each with the facet's marker): the constraints the mesh conforms to exactly, which tetmesh
// -C verifies against. Facet f keeps its place with its first triangle; the others are
// appended (with markers when `in` has them).
MeshData with_cut_facets(const MeshData& in, const Plc& plc);

}  // namespace tetmesh::plc
