// The triangles of every PLC facet, as the intersection test (-d, and every -p run) needs them.
#pragma once

#include <vector>

#include "plc/intersections.h"
#include "plc/plc.h"

namespace tetmesh::plc {

// Each facet triangulated in its plane's projection (triangulate_2d) with its polygons' edges
// as constraints and its hole points; isolated points and internal segments included.
std::vector<FacetTriangle> facet_triangles(const Plc& plc);

}  // namespace tetmesh::plc
