#include "io/msh_cursor.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include "tetmesh/error.h"

namespace tetmesh::io {
namespace {

bool is_space(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

// A token quoted in a message, cut short so that a binary blob cannot flood it.
std::string quoted(std::string_view token) {
  std::string s(token.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return "'" + s + (token.size() > 40 ? "...'" : "'");
}

}  // namespace

MshCursor::MshCursor(std::string_view data, std::string name)
    : data_(data), name_(std::move(name)) {}

void MshCursor::set_binary(Endian endian, int size_bytes) {
  binary_ = true;
  endian_ = endian;
  size_bytes_ = size_bytes;
}

std::string MshCursor::where(std::size_t offset) const {
  offset = std::min(offset, data_.size());
  if (binary_) return name_ + ": byte " + std::to_string(offset);
  // The end of a file that ends with a newline is on its last line, not a line after it.
  std::size_t upto =
      offset == data_.size() && offset > 0 && data_[offset - 1] == '\n' ? offset - 1 : offset;
  long long line = 1 + std::count(data_.begin(), data_.begin() + upto, '\n');
  return name_ + ":" + std::to_string(line);
}

std::vector<long long> MshCursor::lines_of(const std::vector<long long>& offsets) const {
  std::vector<long long> lines;
  lines.reserve(offsets.size());
  std::size_t at = 0;
  long long line = 1;
  for (long long o : offsets) {
    std::size_t target = std::min(static_cast<std::size_t>(o), data_.size());
    if (target < at) at = 0, line = 1;  // out of order: count again from the start
    line += std::count(data_.begin() + at, data_.begin() + target, '\n');
    at = target;
    lines.push_back(line);
  }
  return lines;
}

void MshCursor::fail_at(std::size_t offset, const std::string& message) const {
  throw Error(ErrorKind::Input, where(offset) + ": " + message);
}

bool MshCursor::at_end() {
  while (pos_ < data_.size() && is_space(data_[pos_])) ++pos_;
  return pos_ == data_.size();
}

std::string_view MshCursor::token(const char* what) {
  if (at_end()) fail_at(data_.size(), std::string("file ends where ") + what + " was expected");
  last_ = pos_;
  while (pos_ < data_.size() && !is_space(data_[pos_])) ++pos_;
  return data_.substr(last_, pos_ - last_);
}

void MshCursor::end_line(const char* what) {
  while (pos_ < data_.size() && (data_[pos_] == ' ' || data_[pos_] == '\t' || data_[pos_] == '\r'))
    ++pos_;
  if (pos_ == data_.size()) fail_at(pos_, std::string("file ends after ") + what);
  if (data_[pos_] != '\n') fail_at(pos_, std::string("unexpected text after ") + what);
  ++pos_;
}

void MshCursor::skip_line() {
  std::size_t end = data_.find('\n', pos_);
  pos_ = end == std::string_view::npos ? data_.size() : end + 1;
}

bool MshCursor::skip_past(std::string_view text) {
  std::size_t at = data_.find(text, pos_);
  if (at == std::string_view::npos) return false;
  pos_ = at + text.size();
  return true;
}

std::uint64_t MshCursor::binary_unsigned(std::size_t bytes, const char* what) {
  last_ = pos_;
  if (bytes > remaining())
    fail(std::string("file ends inside ") + what + " (needs " + std::to_string(bytes) + " bytes, " +
         std::to_string(remaining()) + " left)");
  std::uint64_t v = 0;
  for (std::size_t i = 0; i < bytes; ++i) {
    std::size_t k = endian_ == Endian::Little ? bytes - 1 - i : i;
    v = (v << 8) | static_cast<unsigned char>(data_[pos_ + k]);
  }
  pos_ += bytes;
  return v;
}

std::string_view MshCursor::quoted_text(const char* what) {
  if (at_end()) fail_at(data_.size(), std::string("file ends where ") + what + " was expected");
  last_ = pos_;
  if (data_[pos_] != '"') fail(std::string("expected ") + what + " in double quotes");
  std::size_t close = data_.find('"', pos_ + 1);
  if (close == std::string_view::npos) fail(std::string(what) + " has no closing quote");
  std::string_view text = data_.substr(pos_ + 1, close - pos_ - 1);
  pos_ = close + 1;
  return text;
}

std::uint32_t MshCursor::raw_u32(Endian endian, const char* what) {
  Endian saved = endian_;
  endian_ = endian;
  std::uint32_t v = static_cast<std::uint32_t>(binary_unsigned(4, what));
  endian_ = saved;
  return v;
}

long long MshCursor::ascii_integer(const char* what) {
  std::string_view t = token(what);
  long long v = 0;
  auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
  if (ec == std::errc::result_out_of_range)
    fail(std::string(what) + " " + quoted(t) + " is out of range");
  if (ec != std::errc() || p != t.data() + t.size())
    fail(std::string("expected ") + what + " (an integer), found " + quoted(t));
  return v;
}

int MshCursor::integer(const char* what) {
  if (binary_) return static_cast<std::int32_t>(binary_unsigned(4, what));
  long long v = ascii_integer(what);
  if (v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    fail(std::string(what) + " " + std::to_string(v) + " does not fit in an int");
  return static_cast<int>(v);
}

std::uint64_t MshCursor::text_count(const char* what) {
  long long v = ascii_integer(what);
  if (v < 0) fail(std::string(what) + " " + std::to_string(v) + " is negative");
  return static_cast<std::uint64_t>(v);
}

std::uint64_t MshCursor::size(const char* what) {
  if (binary_) return binary_unsigned(static_cast<std::size_t>(size_bytes_), what);
  return text_count(what);
}

double MshCursor::real(const char* what) {
  double d = 0;
  if (binary_) {
    std::uint64_t bits = binary_unsigned(8, what);
    std::memcpy(&d, &bits, sizeof d);
  } else {
    std::string_view t = token(what);
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), d);
    if (ec != std::errc() || p != t.data() + t.size())
      fail(std::string("expected ") + what + " (a number), found " + quoted(t));
  }
  if (!std::isfinite(d)) fail(std::string(what) + " is not a finite number");
  return d;
}

void MshCursor::skip_values(std::uint64_t count, std::size_t bytes, const char* what) {
  if (!binary_) {
    for (std::uint64_t i = 0; i < count; ++i) token(what);
    return;
  }
  last_ = pos_;
  if (count > remaining() / bytes)
    fail(std::string("file ends inside ") + what + " (" + std::to_string(count) + " values of " +
         std::to_string(bytes) + " bytes, " + std::to_string(remaining()) + " bytes left)");
  pos_ += static_cast<std::size_t>(count) * bytes;
}

}  // namespace tetmesh::io
