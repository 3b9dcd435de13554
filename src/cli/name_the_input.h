// An error about the input as a whole ("the PLC encloses no volume: every tetrahedron is
// outside it", "input points: only 0 point(s)") names no place in any file; the CLI leads it
// with the input file's name, as the readers' own errors do, so a message in a script's log
// still says which file it was about.
#pragma once

#include <string>

#include "tetmesh/error.h"

namespace tetmesh::cli {

// `e` unchanged when it is not about the input (usage, io, cancelled, internal) or already
// names the file (its name without folders); else the same kind with "INPUT_PATH: " before
// the message, the path as given, as the readers write it.
Error name_the_input(const Error& e, const std::string& input_path);

}  // namespace tetmesh::cli
