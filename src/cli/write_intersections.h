// -d on the command line: writes what the library found and fails the run when anything does.
#pragma once

#include <functional>
#include <string>

#include "cli/file_naming.h"
#include "tetmesh/mesh_data.h"
#include "tetmesh/options.h"

namespace tetmesh::cli {

// `found` is tetrahedralize()'s answer under -d (points, intersecting triangles, no tets).
// Nothing intersects: writes no file and returns. Otherwise writes xxx.1.node (every input
// point, unless -N or -I) and xxx.1.face (the intersecting triangles, unless -F), then throws
// Error{Infeasible}: an input that intersects itself is never a successful run.
void write_intersections(const InputFiles& files, const Options& options, const MeshData& found,
                         const std::string& command_line,
                         const std::function<void(const std::string&)>& announce);

}  // namespace tetmesh::cli
