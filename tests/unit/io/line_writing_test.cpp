// The pieces under the big writers: the padded-integer formatter (a fast word-at-a-time path
// for small values, the general one for the rest) and write_lines, which formats batches on
// two threads taking turns. Both must give exactly the bytes of the plain formulation.
#include <gtest/gtest.h>

#include <algorithm>
#include <climits>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/number_format.h"
#include "io/write_text_file.h"
#include "tetgen_format_test_util.h"
#include "unit/delaunay/point_sets.h"

namespace tetmesh::io::test {
namespace {

// "%*lld" by hand: the reference for put_padded.
std::string reference_padded(long long v, int width) {
  std::string s = std::to_string(v);
  return std::string(s.size() < static_cast<std::size_t>(width) ? width - s.size() : 0, ' ') + s;
}

void expect_padded(long long v, int width) {
  // Room as the header asks for, filled with a marker to see what is (not) overwritten.
  char buffer[detail::kMaxIntChars + 8];
  std::memset(buffer, '@', sizeof buffer);
  const char* end = detail::put_padded(buffer, v, width);
  ASSERT_EQ(std::string(static_cast<const char*>(buffer), end), reference_padded(v, width))
      << v << " in " << width << " columns";
  ASSERT_LE(end - buffer, static_cast<std::ptrdiff_t>(detail::kMaxIntChars));
}

TEST(LineWriting, PaddedIntegersAtEveryDigitCountAndWidth) {
  std::vector<long long> values = {0, LLONG_MIN, LLONG_MAX, INT_MIN, INT_MAX};
  for (int e = 0; e <= 18; ++e) {  // p = 10^e; 9 * 10^18 still fits a long long
    long long p = 1;
    for (int k = 0; k < e; ++k) p *= 10;
    for (long long v : {p - 1, p, p + 1, 2 * p - 1, 9 * p}) {
      values.push_back(v);
      values.push_back(-v);
    }
  }
  ::tetmesh::testing::Random r(5);
  for (int i = 0; i < 20000; ++i) {
    values.push_back(static_cast<long long>(r.next() % 200000000));
    values.push_back(static_cast<long long>(r.next()) >> (r.next() % 64));
  }
  for (long long v : values)
    for (int width : {0, 1, 4, 5, 7, 8, 9, 12, 20, 24}) expect_padded(v, width);
}

TEST(LineWriting, PaddedIntegersFromZeroToTwoMillionAndEveryEightDigitBoundary) {
  // The word-at-a-time path serves 0 <= v < 10^8 in widths up to 8: every value of the first
  // two million (all digit patterns of .ele/.face indices of a million-point mesh), then a
  // stride through the rest, then the values around each power of ten where the digit count
  // and the division lanes change.
  for (long long v = 0; v < 2000000; ++v) expect_padded(v, v % 2 == 0 ? 5 : 4);
  for (long long v = 2000000; v < 100000000; v += 9973) {
    for (int width : {0, 8}) expect_padded(v, width);
  }
  for (long long p = 1; p <= 100000000; p *= 10) {
    for (long long v = std::max(0ll, p - 3); v <= p + 3; ++v) {
      for (int width = 0; width <= 10; ++width) expect_padded(v, width);
    }
  }
}

// 300 000 items: on two threads in many batches; each line's text depends on its item only.
std::string line_of(std::size_t i) {
  return std::to_string(i * 7919 % 1000003) + (i % 3 == 0 ? " x\n" : "\n");
}

TEST(LineWriting, BatchesOnTwoThreadsReachTheFileInOrder) {
  const std::string path = temp_path("lines.txt");
  for (std::size_t count :
       {std::size_t{0}, std::size_t{1}, std::size_t{99999}, std::size_t{300000}}) {
    std::string expected = "header\n";
    for (std::size_t i = 0; i < count; ++i) expected += line_of(i);
    expected += "footer\n";
    {
      detail::StreamingTextFile file(path);
      file.text() = "header\n";
      detail::write_lines(file, count, 16, [](std::size_t begin, std::size_t end, char* p) {
        for (std::size_t i = begin; i < end; ++i) {
          const std::string line = line_of(i);
          std::memcpy(p, line.data(), line.size());
          p += line.size();
        }
        return p;
      });
      file.text() += "footer\n";
      file.finish();
    }
    EXPECT_TRUE(read_file(path) == expected) << count << " lines";
  }
  std::remove(path.c_str());
}

TEST(LineWriting, AFailureInEitherThreadStopsBothAndIsRethrown) {
  const std::string path = temp_path("failing.txt");
  for (std::size_t failing : {std::size_t{10}, std::size_t{250000}}) {
    detail::StreamingTextFile file(path);
    EXPECT_THROW(detail::write_lines(file, 300000, 16,
                                     [&](std::size_t begin, std::size_t end, char* p) {
                                       if (begin <= failing && failing < end)
                                         throw std::runtime_error("format failed");
                                       return p;
                                     }),
                 std::runtime_error);
  }
  std::remove(path.c_str());
}

}  // namespace
}  // namespace tetmesh::io::test
