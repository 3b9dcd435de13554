// The progress line of a long tetmesh run: "tetmesh: facets 45%" on stderr, rewritten in place.
//
// Shown only when stderr is a terminal and -Q is off, and only once the run has taken longer
// than two seconds (TETMESH_PROGRESS_AFTER=<seconds> changes that, e.g. 0 in tests), so short
// runs, files and piped output never contain it. Anything else printed to the terminal must
// call clear() first, so that lines do not mix.
#pragma once

#include <chrono>
#include <string>
#include <string_view>

namespace tetmesh::cli {

class ProgressLine {
 public:
  // `enabled` false: never draws (e.g. -Q). Otherwise draws only if stderr is a terminal.
  explicit ProgressLine(bool enabled);
  ~ProgressLine() { clear(); }

  // Redraws the line when the phase or the whole percentage changed.
  void update(std::string_view phase, double fraction);
  // Erases the line if it is shown.
  void clear();

 private:
  bool enabled_;
  double delay_seconds_ = 2.0;
  std::chrono::steady_clock::time_point start_;
  std::string shown_;  // the text on the terminal now, empty when none
};

}  // namespace tetmesh::cli
