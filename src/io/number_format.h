// The number columns of the big writers (.node, .ele, .face), written at a pointer (no
// terminating NUL) and returning the end: each line is built in a batch buffer, without a
// temporary string per number.
//
// Room: a padded integer takes at most max(width, 20) chars; callers keep width <=
// kMaxIntChars and leave kMaxIntChars bytes of room, because padding and digits are stored in
// whole 8-byte words whose bytes past the field are scratch the next field overwrites. A double
// takes at most kMaxDoubleChars.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace tetmesh::io::detail {

constexpr std::size_t kMaxIntChars = 24;
constexpr std::size_t kMaxDoubleChars = 32;

// Shortest round-trip form, as format_double().
char* put_double(char* p, double value);

// Any value and width (the digit-by-digit path).
char* put_padded_general(char* p, long long value, int width);

#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
// The eight decimal digits of v < 10^8 as bytes 0..9, the leftmost digit in the low byte, all
// computed side by side in one 64-bit word: split into two 4-digit lanes of 32 bits, each lane
// into two 2-digit lanes of 16 bits, each of those into tens and units. Division by 100 and 10
// of small lanes is a multiply and shift (v * 10486 >> 20 == v / 100 for v < 10^4, v * 103 >>
// 10 == v / 10 for v < 100), so there is no loop, no table and no branch on the digit count.
inline std::uint64_t decimal_digits8(std::uint32_t v) {
  const std::uint64_t halves = (v / 10000) | static_cast<std::uint64_t>(v % 10000) << 32;
  const std::uint64_t hundreds = (halves * 10486 >> 20) & 0x0000007F0000007Full;
  const std::uint64_t pairs = hundreds | (halves - 100 * hundreds) << 16;
  const std::uint64_t tens = (pairs * 103 >> 10) & 0x000F000F000F000Full;
  return tens | (pairs - 10 * tens) << 8;
}
#endif

// Right-aligns `value` in `width` columns, as TetGen's "%5d"-style columns do.
inline char* put_padded(char* p, long long value, int width) {
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
  // The common case of the columns (indices below 10^8 in at most 8 columns) with one 8-byte
  // store: the leading zero digits become the padding, then the word is shifted so that the
  // field is `width` (or the digit count) wide. 3x faster than the digit loop on .ele files.
  if (value >= 0 && value < 100000000 && width <= 8) {
    const std::uint64_t digits = decimal_digits8(static_cast<std::uint32_t>(value));
    // Leading zero digits are zero low bytes; the last digit always counts, even for 0.
    const int zeros = __builtin_ctzll(digits | std::uint64_t{1} << 56) / 8;
    const int columns = width > 8 - zeros ? width : 8 - zeros;
    const std::uint64_t lead = (std::uint64_t{1} << (8 * zeros)) - 1;
    std::uint64_t word =
        ((digits + 0x3030303030303030ull) & ~lead) | (0x2020202020202020ull & lead);
    word >>= 8 * (8 - columns);
    std::memcpy(p, &word, 8);
    return p + columns;
  }
#endif
  return put_padded_general(p, value, width);
}

}  // namespace tetmesh::io::detail
