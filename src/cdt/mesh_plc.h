// -p: the constrained Delaunay tetrahedralization of a PLC, from input MeshData to output.
// Phases: PLC model and checks (plc/build_plc), exact self-intersection test (plc/intersections),
// Delaunay tetrahedralization of the vertices, boundary recovery (recovery.h), removal of the
// exterior and holes and region attributes (carve_domain.h), output fields (output/plc_output).
#pragma once

#include "tetmesh/mesh_data.h"
#include "tetmesh/options.h"
#include "report/progress.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::cdt {

// `progress` gets the phases of tetrahedralize.h's ProgressCallback and may cancel the run.
MeshData mesh_plc(const Options& options, const MeshData& in, const LogSink& log,
                  report::Progress& progress);

}  // namespace tetmesh::cdt
