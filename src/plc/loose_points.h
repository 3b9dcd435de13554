// Input points that belong to no facet but lie exactly inside one become points of that facet.
//
// A .poly file may list a point that lies in a facet's plane, inside it, without naming it in
// the facet. Left alone it would sit in the interior of a facet triangle, which then can never
// be a mesh face, and recovery would refine around it forever. As a facet point it is simply a
// vertex of the facet's triangulation. (A facet corner inside another facet is an intersection
// and is refused by the intersection test instead.)
#pragma once

#include <cstddef>
#include <vector>

#include "plc/intersections.h"
#include "plc/plc.h"

namespace tetmesh::plc {

// `triangles`: the facets' triangles (facet_triangles). Returns how many points were added.
std::size_t adopt_loose_points(Plc& plc, const std::vector<FacetTriangle>& triangles);

}  // namespace tetmesh::plc
