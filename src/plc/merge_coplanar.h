// Merging of exactly coplanar neighbouring facets (the default of -p; -M turns it off).
//
// Two facets that share an edge, lie in exactly the same plane (exact orient3d), carry the same
// marker and lie on opposite sides of that edge become one facet, and the edge between them
// stops being a segment: recovery then need not make that edge a mesh edge, which on CAD
// surfaces (planar faces cut into long thin triangles) saves most Steiner points. The output
// boundary still covers exactly the input surface: only edges inside a plane disappear.
// An edge that a third facet also uses stays a segment. Only facets made of one polygon
// without holes are merged (the surface formats, and most .poly files).
#pragma once

#include <cstddef>

#include "plc/plc.h"

namespace tetmesh::plc {

// Returns the number of facets merged away. Merged facets keep the kept edges as 2-corner
// polygons and their other vertices as 1-corner polygons; segments are recomputed.
std::size_t merge_coplanar_facets(Plc& plc);

}  // namespace tetmesh::plc
