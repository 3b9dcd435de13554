// One cross-check: an input run through tetmesh and tetgen with the same (mapped) switches,
// both outputs verified with tetverify, then compared with each other.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "compare_meshes.h"

namespace tetdiff {

enum class Status {
  Agree,           // both ran, both verify, no difference
  Differ,          // both verify but the meshes differ
  VerifyFailed,    // a side's output fails a tetverify check (differences may be listed too)
  NotImplemented,  // tetmesh exit 5: the switch set has not landed yet
  TetmeshFailed,   // tetmesh did not produce a readable mesh
  TetgenFailed,    // the reference did not produce a readable mesh
  Unreadable,      // the input itself cannot be read (tetmesh::io) or does not exist
};
const char* to_string(Status s);

struct SideSummary {
  std::string name;
  std::string process;  // "exit 0", "signal 6 (Aborted)", ...
  int exit_code = -1;
  double seconds = 0;
  long peak_kib = 0;
  long long points = -1, tets = -1;   // -1: no mesh
  long long steiner_points = -1;      // PLCs: used vertices beyond the input points; -1: none
  bool ran_ok = false;                // exit 0 and outputs read
  bool verified = false;              // every applicable tetverify check passed
  std::vector<std::string> problems;  // failure lines: error message, failed checks + offenders
  std::vector<std::string> failed_checks;
};

struct Row {
  std::string input, switches;
  long long input_points = -1;     // points of the input as tetmesh reads it
  Status status = Status::Agree;
  SideSummary tetmesh, tetgen;
  Comparison comparison;
  std::vector<std::string> notes;  // switch mapping notes
  std::string input_error;         // Unreadable: why the input cannot be read
};

struct CrossCheckConfig {
  std::string tetmesh_program, tetgen_program;
  std::string scratch;  // folder for this input's two side folders (created)
  double timeout_seconds = 0;
  std::size_t max_items = 5;  // differing items / offenders reported per kind
};

// Never throws for a failing mesher or a broken mesh (those are statuses); throws
// tetmesh::Error{Usage} for a switch string tetdiff cannot map.
Row cross_check(const std::string& input, const std::string& switches, const CrossCheckConfig& c);

}  // namespace tetdiff
