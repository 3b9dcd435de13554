#include "io/write_text_file.h"

#include "io/text_writer.h"

namespace tetmesh::io::detail {

void write_text_file(const std::string& path, const std::string& text) {
  std::ofstream file = open_for_writing(path);
  file << text;
  finish_writing(file, path);
}

StreamingTextFile::StreamingTextFile(const std::string& path)
    : path_(path), file_(open_for_writing(path)) {
  text_.reserve(kBlock + 4096);
}

void StreamingTextFile::write_block() {
  file_.write(text_.data(), static_cast<std::streamsize>(text_.size()));
  if (!file_) finish_writing(file_, path_);  // throws Error{Io} naming the file
  text_.clear();
}

void StreamingTextFile::write(const char* data, std::size_t size) {
  if (!text_.empty()) write_block();
  if (size == 0) return;
  file_.write(data, static_cast<std::streamsize>(size));
  if (!file_) finish_writing(file_, path_);
}

void StreamingTextFile::finish() {
  write_block();
  finish_writing(file_, path_);
}

bool BatchTurns::wait(std::size_t k) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return next_ == k || error_; });
  return !error_;
}

void BatchTurns::done(std::size_t k) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    next_ = k + 1;
  }
  changed_.notify_all();
}

void BatchTurns::fail(std::exception_ptr error) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = error;
  }
  changed_.notify_all();
}

void BatchTurns::rethrow() {
  if (error_) std::rethrow_exception(error_);
}

}  // namespace tetmesh::io::detail
