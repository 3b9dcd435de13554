// Assembles the output MeshData of a constrained Delaunay tetrahedralization of a PLC.
#pragma once

#include "cdt/carve_domain.h"
#include "cdt/cdt_mesh.h"
#include "cdt/recovery.h"
#include "plc/plc.h"
#include "tetmesh/mesh_data.h"
#include "tetmesh/options.h"

namespace tetmesh::output {

// Points: the PLC's vertices in vertex order (those no kept tet uses are dropped unless -J),
// then the Steiner points the kept tets use, in insertion order; attributes copied for input
// points, interpolated for Steiner points (steiner_attributes.h). Markers as manual 4.1.1: a nonzero input marker, else the
// nonzero marker of a facet the point lies on, else 1 on the boundary, else 0.
// Tets: the kept tets (positive), with the region attribute under -A/-AA. Faces: every marked
// face (domain boundary and internal facets) once, with its facet's marker — or 1 when the
// input has no facet markers and the face bounds the domain; -f adds the other faces with
// marker 0. Neighbours -1 across the domain boundary. -e: every edge, marker 1 on the PLC's
// segments (as tetgen -pe writes them), else 0; -o2 nodes as for point sets.
MeshData build_plc_output(const Options& options, const MeshData& in, const plc::Plc& plc,
                          const cdt::CdtMesh& mesh, const cdt::Recovery& recovery,
                          const cdt::Domain& domain);

}  // namespace tetmesh::output
