// No vertex may lie inside a segment: a vertex exactly inside a polygon edge (of any facet)
// becomes an extra corner of every polygon using that edge.
#pragma once

#include <vector>

#include "plc/plc.h"

namespace tetmesh::plc {

// Splits the facets' polygon edges at every vertex of points lying exactly in their interior
// (exact collinearity, strict betweenness). A 2-corner polygon becomes a chain of 2-corner
// polygons. Candidates come from a box tree over the edges, so the cost is O((V + E) log E)
// plus the vertices inside edge boxes. Returns the number of splits made.
std::size_t split_edges_at_vertices(const std::vector<double>& points,
                                    std::vector<PlcFacet>& facets);

}  // namespace tetmesh::plc
