// Writes the output files the switches select, after checking that none of them is an input.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cli/file_naming.h"
#include "tetmesh/mesh_data.h"
#include "tetmesh/options.h"

namespace tetmesh::cli {

struct OutputFile {
  std::string path;
  enum class Format {
    Node, Ele, Face, Edge, Neigh, Medit, Gid, GidFaces, Gmsh, Off, Vtk, Vtu
  } format;
};

// The files this run will write, in order (manual 3.2.9 for -N -E -F -I, -e -n -g -G -O; then
// tetmesh's -GG, -k and -kk, which -N -E -F do not suppress).
std::vector<OutputFile> planned_outputs(const InputFiles& files, const Options& options,
                                        const MeshData& out);

// Throws Error{Usage} if a planned output would overwrite one of the input files.
void check_no_overwrite(const InputFiles& files, const std::vector<OutputFile>& outputs);

// Writes them; `command_line` goes into each footer. `announce` gets "Writing <path>." lines.
void write_outputs(const std::vector<OutputFile>& outputs, const Options& options,
                   const MeshData& out, const std::string& command_line,
                   const std::function<void(const std::string&)>& announce);

}  // namespace tetmesh::cli
