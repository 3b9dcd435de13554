// -i with -p: the points of xxx-a.node that lie inside the domain become vertices of the CDT.
//
// Each point is located; one in a kept tet is inserted by the constrained Bowyer-Watson
// insertion (cdt_mesh.h), which never crosses a facet, so the recovered boundary stays. Points
// outside the domain or in holes are counted and left out, as are points that coincide with a
// vertex or lie exactly on a facet (a facet's triangles are not split for them).
#pragma once

#include <cstddef>
#include <vector>

#include "cdt/carve_domain.h"
#include "cdt/cdt_mesh.h"

namespace tetmesh::cdt {

struct ExtraPoints {
  std::size_t inserted = 0, outside = 0, duplicate = 0, on_facet = 0;
  std::size_t refused = 0;  // no valid cavity without removing a vertex
};

// `domain` must describe `mesh` as it is; the caller carves again afterwards (tets change).
ExtraPoints insert_extra_points(CdtMesh& mesh, const Domain& domain, const std::vector<double>& xyz);

}  // namespace tetmesh::cdt
