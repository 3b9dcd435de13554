#include "io/point_lines_scan.h"

#include <charconv>
#include <climits>
#include <cmath>
#include <cstring>
#include <exception>
#include <thread>

#include "memory/huge_pages.h"

namespace tetmesh::io::detail {
namespace {

// The separators of TextReader: blanks within a line, then '\n', '#' and the end of the text.
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

class Scanner {
 public:
  Scanner(const char* p, const char* end) : p_(p), end_(end) {}

  // Moves to the first token of the next line holding one; false at the end of the text.
  bool next_record() {
    for (;;) {
      while (p_ < end_ && is_blank(*p_)) ++p_;
      if (p_ == end_) return false;
      if (*p_ == '#') {
        const void* nl = std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_));
        if (!nl) return false;
        p_ = static_cast<const char*>(nl);
      }
      if (*p_ != '\n') return true;
      ++p_;
    }
  }

  // A token ends at a blank, '\n', '#' or the end of the text; anything else glued on fails.
  bool token_ended() const { return p_ == end_ || is_blank(*p_) || *p_ == '\n' || *p_ == '#'; }

  // One blank-separated token that is exactly an int (TextReader::to_int's first case).
  bool take_int(long long& v) {
    skip_blanks();
    const auto res = std::from_chars(p_, end_, v);
    if (res.ec != std::errc() || res.ptr == p_) return false;
    p_ = res.ptr;
    return token_ended() && v >= INT_MIN && v <= INT_MAX;
  }

  // One token that is exactly a finite double (TextReader::to_double without the '+' case).
  bool take_double(double& v) {
    skip_blanks();
    const auto res = std::from_chars(p_, end_, v);
    if (res.ec != std::errc() || res.ptr == p_) return false;
    p_ = res.ptr;
    return token_ended() && std::isfinite(v);
  }

  // Only blanks and a comment may follow on the line; moves past the '\n'.
  bool end_record() {
    skip_blanks();
    if (p_ < end_ && *p_ == '#') {
      const void* nl = std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_));
      p_ = nl ? static_cast<const char*>(nl) : end_;
    }
    if (p_ == end_) return true;
    if (*p_ != '\n') return false;
    ++p_;
    return true;
  }

 private:
  void skip_blanks() {
    while (p_ < end_ && is_blank(*p_)) ++p_;
  }
  const char* p_;
  const char* end_;
};

// Where the second half starts: just after the first '\n' at or past the middle.
std::size_t split_point(std::string_view text) {
  const std::size_t mid = text.size() / 2;
  const std::size_t nl = text.find('\n', mid);
  return nl == std::string_view::npos ? text.size() : nl + 1;
}

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

}  // namespace

bool scan_point_lines(std::string_view text, int num_attributes, bool has_markers,
                      ScannedPoints& out) {
  Scanner s(text.data(), text.data() + text.size());
  long long expected = out.first_number + static_cast<long long>(out.count);
  while (s.next_record()) {
    long long number = 0;
    // Point numbers are never negative (first_number -1 means "no line yet"); the slow path
    // names the bad number.
    if (!s.take_int(number) || number < 0) return false;
    if (out.first_number < 0) out.first_number = expected = number;
    if (number != expected) return false;
    ++expected;
    for (int k = 0; k < 3; ++k) {
      double x;
      if (!s.take_double(x)) return false;
      out.points.push_back(x);
    }
    for (int k = 0; k < num_attributes; ++k) {
      double a;
      if (!s.take_double(a)) return false;
      out.attributes.push_back(a);
    }
    if (has_markers) {
      long long marker = 0;
      if (!s.take_int(marker)) return false;
      out.markers.push_back(static_cast<int>(marker));
    }
    if (!s.end_record()) return false;
    ++out.count;
  }
  return true;
}

bool scan_point_lines_parallel(std::string_view text, int num_attributes, bool has_markers,
                               ScannedPoints& out) {
  const std::size_t split = split_point(text);
  // The second half's own arrays, sized from its bytes: a point line holds 4 + num_attributes
  // (+1) numbers and as many separators, so never more than the text could hold (a header may
  // declare any number of attributes). Untouched pages cost nothing; the advice keeps the
  // touched ones few.
  ScannedPoints second;
  const std::size_t room =
      (text.size() - split) / (2 * (4 + static_cast<std::size_t>(num_attributes)));
  memory::reserve_huge(second.points, 3 * room);
  if (num_attributes > 0) memory::reserve_huge(second.attributes, room * num_attributes);
  if (has_markers) memory::reserve_huge(second.markers, room);
  // A failure to grow an array (std::bad_alloc) in either half is rethrown here, after the
  // join, never left to end the program.
  bool second_ok = false;
  std::exception_ptr second_error;
  std::thread other([&] {
    try {
      second_ok = scan_point_lines(text.substr(split), num_attributes, has_markers, second);
    } catch (...) {
      second_error = std::current_exception();
    }
  });
  bool first_ok = false;
  try {
    first_ok = scan_point_lines(text.substr(0, split), num_attributes, has_markers, out);
  } catch (...) {
    other.join();
    throw;
  }
  other.join();
  if (second_error) std::rethrow_exception(second_error);
  if (!first_ok || !second_ok) return false;
  if (second.count == 0) return true;
  if (out.count > 0 && second.first_number != out.first_number + static_cast<long long>(out.count))
    return false;
  if (out.count == 0) out.first_number = second.first_number;
  append(out.points, second.points);
  append(out.attributes, second.attributes);
  append(out.markers, second.markers);
  out.count += second.count;
  return true;
}

}  // namespace tetmesh::io::detail
