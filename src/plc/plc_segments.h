// The segments of a PLC: its facets' distinct polygon edges.
#pragma once

#include <vector>

#include "plc/plc.h"

namespace tetmesh::plc {

// Every edge of every polygon (2-corner polygons included) once, a < b, sorted by (a, b),
// each listing the facets whose polygons contain it (ascending, once each).
std::vector<Segment> collect_segments(const std::vector<PlcFacet>& facets);

}  // namespace tetmesh::plc
