// Delaunay tetrahedralization of a point set, as the library's tetrahedralize() runs it when
// neither -p nor -r is given (manual section 3.3.1).
#pragma once

#include "tetmesh/mesh_data.h"
#include "tetmesh/options.h"
#include "report/progress.h"
#include "tetmesh/tetrahedralize.h"

namespace tetmesh::delaunay {

// Input: in.points (+ attributes, markers). Output: the Delaunay tetrahedralization with the
// fields the switches select (see tetrahedralize.h). Throws Error{Input} for fewer than four
// distinct points or all points coplanar.
// `progress` gets the phases of tetrahedralize.h's ProgressCallback and may cancel the run.
MeshData mesh_point_set(const Options& options, const MeshData& in, const LogSink& log,
                  report::Progress& progress);

}  // namespace tetmesh::delaunay
