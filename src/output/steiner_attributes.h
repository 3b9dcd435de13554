// Point attributes of the points a -p run adds, interpolated from the input's (as TetGen does):
// linearly along the segment a point splits, barycentrically in the facet triangle holding it,
// barycentrically in a tet of its neighbours for an interior point -Y put in (the tet of its
// star's vertices that holds it deepest), and the -i file's own attributes for an added point.
// Doubles: attributes describe, they decide nothing.
#pragma once

#include <vector>

#include "cdt/cdt_mesh.h"
#include "plc/plc.h"
#include "tetmesh/mesh_data.h"

namespace tetmesh::output {

// The attributes of every mesh vertex, `na` each: `vertex_attributes` holds the PLC vertices'
// (na per vertex, vertex order); Steiner points are appended in mesh order. Attributes of a
// point added by -i come from in.add_point_attributes when it has na columns, else 0.
std::vector<double> steiner_point_attributes(const plc::Plc& plc, const cdt::CdtMesh& mesh,
                                             const MeshData& in, std::size_t na,
                                             const std::vector<double>& vertex_attributes);

}  // namespace tetmesh::output
