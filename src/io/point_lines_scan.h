// A fast, message-free scan of .node point lines, for the big files where the general
// TextReader path costs most of the read.
//
// It accepts only what the TextReader path accepts and returns the same numbers, so when it
// succeeds its result is the reader's. It gives no reasons: on anything unusual (a '+' sign,
// "1.0" as an integer, a stray token, a wrong number) it returns false, and the caller parses
// the text again with TextReader, which then names the problem with file and line.
#pragma once

#include <cstddef>
#include <string_view>
#include <vector>

namespace tetmesh::io::detail {

struct ScannedPoints {
  std::vector<double> points;      // 3 per line
  std::vector<double> attributes;  // num_attributes per line
  std::vector<int> markers;        // 1 per line when markers are read
  long long first_number = -1;     // number of the first line, -1 when no line was found
  std::size_t count = 0;           // point lines found
};

// Scans every line of `text` (a whole number of lines: it starts at a line start) as
// "<n> <x> <y> <z> <attributes...> [marker]" with n counting up by one from line to line; blank
// and comment lines are skipped. Appends to `out` (whose vectors the caller may have reserved).
// False when some line is not such a point line.
bool scan_point_lines(std::string_view text, int num_attributes, bool has_markers,
                      ScannedPoints& out);

// The same on two threads for big texts, split at a line boundary near the middle; the halves
// are joined in order and checked to number on from each other. Same result as one scan.
bool scan_point_lines_parallel(std::string_view text, int num_attributes, bool has_markers,
                               ScannedPoints& out);

}  // namespace tetmesh::io::detail
