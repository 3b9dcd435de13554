#include "cli/progress_line.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace tetmesh::cli {

ProgressLine::ProgressLine(bool enabled)
    : enabled_(enabled && isatty(STDERR_FILENO) == 1), start_(std::chrono::steady_clock::now()) {
  if (const char* after = std::getenv("TETMESH_PROGRESS_AFTER")) {
    char* end = nullptr;
    const double seconds = std::strtod(after, &end);
    if (end != after && seconds >= 0) delay_seconds_ = seconds;
  }
}

void ProgressLine::update(std::string_view phase, double fraction) {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (elapsed < delay_seconds_) return;
  const int percent = static_cast<int>(fraction * 100.0);
  const std::string text =
      "tetmesh: " + std::string(phase) + " " + std::to_string(percent < 100 ? percent : 100) + "%";
  if (text == shown_) return;
  // Carriage return and "erase to end of line" (ECMA-48 EL): the line is rewritten in place.
  std::fprintf(stderr, "\r%s\033[K", text.c_str());
  std::fflush(stderr);
  shown_ = text;
}

void ProgressLine::clear() {
  if (shown_.empty()) return;
  std::fputs("\r\033[K", stderr);
  std::fflush(stderr);
  shown_.clear();
}

}  // namespace tetmesh::cli
