// File naming of the tetmesh command line (manual sections 3.1, 3.2, 4).
//
//   tetmesh xxx.node         reads xxx.node                   writes xxx.1.*
//   tetmesh -p xxx           reads xxx.poly, else xxx.smesh   writes xxx.1.*
//   tetmesh -p xxx.off       (also .ply .stl .mesh .msh .poly .smesh)
//   tetmesh -r xxx.1         reads xxx.1.node/.ele (+ .face .edge .vol if present) writes xxx.2.*
//   -i                       also reads xxx-a.node (xxx = input name without extension)
//   -p ...                   also reads xxx.var when present
//   -I                       output xxx.* without iteration number, and no .node is written
// A trailing ".<digits>" of the input name is its iteration number: the output gets the next one.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "tetmesh/options.h"

namespace tetmesh::cli {

enum class InputKind { Node, Poly, Smesh, Off, Ply, Stl, Medit, Gmsh, Mesh /* -r: .node + .ele */ };

struct InputFiles {
  InputKind kind = InputKind::Node;
  std::string main_path;                 // the file whose format is `kind` (.node for -r)
  std::string base;                      // input name without its extension
  std::string ele_path;                  // -r only
  std::optional<std::string> face_path;  // -r: present files only
  std::optional<std::string> edge_path;
  std::optional<std::string> vol_path;
  std::optional<std::string> var_path;   // -p / -r with .var beside the input
  std::optional<std::string> add_node_path;  // -i
  std::string output_base;               // xxx.1, xxx.2, or xxx with -I
};

// Resolves what to read and where to write. Checks existence of the files it must read and
// throws Error{Usage} / Error{Io} with a clear message when something is missing or the switch
// combination would overwrite the input.
InputFiles resolve_files(const std::string& input_name, const Options& options);

// "xxx.1" -> "xxx.2", "xxx" -> "xxx.1".
std::string next_iteration_name(const std::string& base);

// Every path that the run reads (for the never-overwrite-input check).
std::vector<std::string> input_paths(const InputFiles& files);

}  // namespace tetmesh::cli
