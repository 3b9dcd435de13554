// Progress of one tetrahedralize() run, reported through the user's ProgressCallback.
//
// A run is a sequence of phases ("delaunay", "segments", ...). Loops tell their Progress how far
// they are; it calls the callback only when another 1% of the phase is done (so a hot loop pays
// one comparison per item), and once with fraction 1 when the phase ends. When the callback
// returns false the run is cancelled: step() throws Error{Cancelled} on the calling thread.
// Loops running on several threads use note() (never throws) on the calling thread only and
// call throw_if_cancelled() once the other threads have joined.
#pragma once

#include <cstddef>
#include <string>

#include "tetmesh/tetrahedralize.h"

namespace tetmesh::report {

class Progress {
 public:
  Progress() = default;  // reports nothing, never cancels
  explicit Progress(const ProgressCallback& callback) : callback_(callback ? &callback : nullptr) {}
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  // Ends the phase under way (if any) and starts `name`, which expects `total` items.
  void begin(const char* name, std::size_t total);
  // `done` of the phase's items are finished. Throws Error{Cancelled} if the user cancels.
  void step(std::size_t done) {
    if (done >= next_report_) report(done, true);
  }
  // As step(), but records a cancellation instead of throwing (for threaded loops).
  void note(std::size_t done) {
    if (done >= next_report_) report(done, false);
  }
  void throw_if_cancelled() const;
  // Reports the phase complete (fraction 1); begin() does it for the phase before. The
  // destructor does not (it may run while an error unwinds).
  void end();
  ~Progress() { end_quietly(); }

  bool cancelled() const { return cancelled_; }

 private:
  void report(std::size_t done, bool may_throw);
  void end_quietly();

  const ProgressCallback* callback_ = nullptr;
  std::string phase_;
  std::size_t total_ = 0;
  std::size_t next_report_ = static_cast<std::size_t>(-1);  // nothing to report yet
  bool in_phase_ = false;
  bool cancelled_ = false;
};

}  // namespace tetmesh::report
