#include "io/number_format.h"

#include <charconv>

namespace tetmesh::io::detail {
namespace {

constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

}  // namespace

char* put_padded_general(char* p, long long value, int width) {
  // Count the digits, pad, then write the digits from the right two at a time.
  unsigned long long u = value < 0 ? 0ull - static_cast<unsigned long long>(value)
                                   : static_cast<unsigned long long>(value);
  int digits = 1;
  for (unsigned long long t = u; t >= 10 && digits < 20; t /= 10) ++digits;
  const int len = digits + (value < 0 ? 1 : 0);
  if (len < width) {
    // Fixed-size stores instead of a memset call: p has kMaxIntChars bytes of room (see .h).
    static constexpr char kSpaces[] = "                        ";
    std::memcpy(p, kSpaces, 8);
    if (width > 8) std::memcpy(p + 8, kSpaces, 16);
    p += width - len;
  }
  if (value < 0) *p++ = '-';
  char* q = p + digits;
  while (u >= 100) {
    const unsigned r = static_cast<unsigned>(u % 100);
    u /= 100;
    q -= 2;
    std::memcpy(q, kPairs + 2 * r, 2);
  }
  if (u >= 10) {
    std::memcpy(q - 2, kPairs + 2 * u, 2);
  } else {
    q[-1] = static_cast<char>('0' + u);
  }
  return p + digits;
}

char* put_double(char* p, double value) {
  // std::to_chars without a precision gives the shortest round-trip representation.
  const auto res = std::to_chars(p, p + kMaxDoubleChars, value);
  if (res.ec != std::errc()) {
    std::memcpy(p, "nan", 3);
    return p + 3;
  }
  return res.ptr;
}

}  // namespace tetmesh::io::detail
