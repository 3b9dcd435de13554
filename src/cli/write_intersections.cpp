#include "cli/write_intersections.h"

#include <vector>

#include "cli/write_output.h"
#include "tetmesh/error.h"

namespace tetmesh::cli {

void write_intersections(const InputFiles& files, const Options& options, const MeshData& found,
                         const std::string& command_line,
                         const std::function<void(const std::string&)>& announce) {
  if (found.trifaces.empty()) return;
  // The mesh files (.ele, .edge, .neigh, ...) have nothing to say here: only points and faces.
  std::vector<OutputFile> outputs;
  for (const OutputFile& f : planned_outputs(files, options, found))
    if (f.format == OutputFile::Format::Node || f.format == OutputFile::Format::Face)
      outputs.push_back(f);
  check_no_overwrite(files, outputs);
  write_outputs(outputs, options, found, command_line, announce);

  std::string message = "the PLC intersects itself: " + std::to_string(found.num_trifaces()) +
                        " facet triangles meet other facets";
  for (std::size_t i = 0; i < outputs.size(); ++i)
    message += (i ? " and " : " (written to ") + outputs[i].path;
  throw Error(ErrorKind::Infeasible, message + (outputs.empty() ? "" : ")"));
}

}  // namespace tetmesh::cli
