// tetmesh::Error — the one exception type the library throws.
//
// Every failure that a user can cause (bad switches, unreadable or inconsistent files,
// geometry the algorithms cannot mesh) is reported as an Error with a kind and a message that
// names the file, line and entities involved, e.g.
//   "bar.poly:23: facet 5 polygon 1 refers to point 99; only 12 points exist".
// Only src/cli maps kinds to process exit codes (see exit_code()).
#pragma once

#include <stdexcept>
#include <string>

namespace tetmesh {

enum class ErrorKind {
  Usage,           // malformed or contradictory switches, missing arguments
  Io,              // a file cannot be opened, read or written
  Input,           // a file or in-memory input is malformed (counts, indices, numbers)
  Infeasible,      // the input is well formed but cannot be meshed (e.g. intersecting facets)
  NotImplemented,  // the switch parses but its feature has not landed yet
  Cancelled,       // a progress callback asked the run to stop
  Internal,        // a bug in tetmesh: an invariant broke
};

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& message) : std::runtime_error(message), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

// A short lowercase name of the kind ("input", "usage", ...), for messages and JSON.
const char* to_string(ErrorKind kind);

// Process exit code of the tetmesh CLI for an error of this kind (0 is success).
//   1 usage, 2 io, 3 input, 4 infeasible, 5 not implemented, 6 verification failed,
//   7 cancelled, 70 internal
int exit_code(ErrorKind kind);
constexpr int kExitVerificationFailed = 6;

}  // namespace tetmesh
