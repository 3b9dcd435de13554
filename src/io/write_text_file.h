// Writes a whole text (built in memory by a format writer) to a file, or throws Error{Io}.
#pragma once

#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <fstream>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace tetmesh::io::detail {

void write_text_file(const std::string& path, const std::string& text);

// For files too big to build whole in memory (.ele of a million-point mesh is ~250 MB): the
// writer appends small parts (header, footer) to text() and big runs of lines through
// write_lines(), then calls finish(). Opens the file on construction; throws Error{Io} on any
// failure.
class StreamingTextFile {
 public:
  explicit StreamingTextFile(const std::string& path);
  std::string& text() { return text_; }
  void write_if_full() {
    if (text_.size() >= kBlock) write_block();
  }
  void finish();
  // Writes what text() holds, then the `size` bytes at `data`.
  void write(const char* data, std::size_t size);
  void write(const std::string& more) { write(more.data(), more.size()); }

 private:
  static constexpr std::size_t kBlock = std::size_t{1} << 20;
  void write_block();
  std::string path_;
  std::ofstream file_;
  std::string text_;
};

// True when a writer with `items` lines should format them on two threads (two cores, and
// enough lines to pay for starting a thread).
inline bool format_on_two_threads(std::size_t items) {
  return items >= 100000 && std::thread::hardware_concurrency() >= 2;
}

// Batches numbered 0, 1, 2 ... written strictly in that order by two threads; the first
// failure (an exception in either thread) stops both and is rethrown by rethrow().
class BatchTurns {
 public:
  // Blocks until batch k is next; false when a batch failed.
  bool wait(std::size_t k);
  void done(std::size_t k);
  void fail(std::exception_ptr error);
  void rethrow();

 private:
  std::mutex mutex_;
  std::condition_variable changed_;
  std::size_t next_ = 0;
  std::exception_ptr error_;
};

// Bytes of line room per batch: a batch buffer stays in cache and is reused, so the output
// costs no fresh pages (page faults are slow on virtual machines) however big the file.
constexpr std::size_t kBatchRoomBytes = std::size_t{1} << 20;

// Writes the lines of items [0, count) to `file`, after what text() holds: format(begin, end, p)
// writes the lines of items [begin, end) at p, at most `line_room` bytes per item, and returns
// the end of what it wrote. Big outputs go on two threads taking turns: while one writes its
// batch to the file the other formats the next, and batches reach the file in order, so the
// bytes are the same as on one thread.
template <class Format>
void write_lines(StreamingTextFile& file, std::size_t count, std::size_t line_room,
                 const Format& format) {
  const std::size_t batch = std::max<std::size_t>(1, kBatchRoomBytes / line_room);
  file.write(nullptr, 0);  // the header first
  if (!format_on_two_threads(count)) {
    std::unique_ptr<char[]> buffer(new char[std::min(count, batch) * line_room + 1]);
    for (std::size_t b = 0; b < count; b += batch) {
      const char* end = format(b, std::min(count, b + batch), buffer.get());
      file.write(buffer.get(), static_cast<std::size_t>(end - buffer.get()));
    }
    return;
  }
  BatchTurns turns;
  auto work = [&](std::size_t first_batch) {
    try {
      std::unique_ptr<char[]> buffer(new char[batch * line_room]);
      for (std::size_t k = first_batch; k * batch < count; k += 2) {
        const std::size_t b = k * batch;
        const char* end = format(b, std::min(count, b + batch), buffer.get());
        if (!turns.wait(k)) return;
        file.write(buffer.get(), static_cast<std::size_t>(end - buffer.get()));
        turns.done(k);
      }
    } catch (...) {
      turns.fail(std::current_exception());
    }
  };
  std::thread other(work, std::size_t{1});
  work(0);
  other.join();
  turns.rethrow();
}

}  // namespace tetmesh::io::detail
