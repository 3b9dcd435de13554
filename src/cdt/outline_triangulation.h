// Triangulating the outline of a removed Steiner point's fan in its facet's plane (-Y,
// remove_boundary_vertex.h). The outline is a simple polygon of mesh vertices, projected by
// dropping one axis; exact orient2d decides, except that three points of one PLC segment count
// as collinear (they are by construction, though rounding may have moved a Steiner point off
// the line).
#pragma once

#include <array>
#include <cstddef>
#include <set>
#include <vector>

#include "cdt/cdt_mesh.h"
#include "plc/plc.h"

namespace tetmesh::cdt {

using OutlineTri = std::array<VertexId, 3>;

// Triangles covering `outline`, taking at each step the valid ear of best shape, but first any
// ear that is in `preferred` (sorted corners); empty when no ear is found.
std::vector<OutlineTri> best_ear_triangulation(const CdtMesh& mesh, const plc::Plc& plc,
                                               const std::vector<VertexId>& outline, int axis,
                                               const std::set<OutlineTri>& preferred);

// Up to `limit` triangulations of `outline` (the same rules), for the search over fans in
// remove_boundary_vertex.cpp.
std::vector<std::vector<OutlineTri>> triangulations(const CdtMesh& mesh, const plc::Plc& plc,
                                                    const std::vector<VertexId>& outline,
                                                    int axis, std::size_t limit);

}  // namespace tetmesh::cdt
