#include "report/progress.h"

#include <algorithm>

#include "tetmesh/error.h"

namespace tetmesh::report {

void Progress::begin(const char* name, std::size_t total) {
  end();
  if (!callback_) return;
  phase_ = name;
  total_ = total;
  in_phase_ = true;
  next_report_ = 0;  // announce the phase at its first step (fraction 0)
  report(0, true);
}

void Progress::report(std::size_t done, bool may_throw) {
  if (!callback_ || !in_phase_ || cancelled_) {
    next_report_ = static_cast<std::size_t>(-1);
    return;
  }
  const double fraction = total_ > 0 ? std::min(1.0, static_cast<double>(done) / total_) : 0.0;
  // The next report after one more percent; phases of unknown length report every 4096 items.
  const std::size_t stride = total_ > 0 ? std::max<std::size_t>(1, total_ / 100) : 4096;
  next_report_ = done + stride;
  if (!(*callback_)(phase_, fraction)) {
    cancelled_ = true;
    next_report_ = static_cast<std::size_t>(-1);
    if (may_throw) throw_if_cancelled();
  }
}

void Progress::throw_if_cancelled() const {
  if (cancelled_)
    throw Error(ErrorKind::Cancelled, "the run was cancelled by its progress callback during " +
                                          phase_);
}

void Progress::end() {
  if (!in_phase_) return;
  in_phase_ = false;
  next_report_ = static_cast<std::size_t>(-1);
  if (cancelled_) throw_if_cancelled();
  if (!(*callback_)(phase_, 1.0)) {
    cancelled_ = true;
    throw_if_cancelled();
  }
}

void Progress::end_quietly() {
  // A destructor must not throw: the phase's completion is not reported when unwinding or when
  // the run ends without calling end().
  in_phase_ = false;
}

}  // namespace tetmesh::report
