#include "io/node_list.h"

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <vector>

#include "io/format_checks.h"
#include "io/point_lines_scan.h"
#include "io/text_writer.h"
#include "io/write_text_file.h"
#include "memory/huge_pages.h"
#include "tetmesh/error.h"

namespace tetmesh::io::detail {

namespace {

// Points from the whole rest of the text by the fast scan, when it gives exactly what the
// TextReader loop would: `count` consecutive points numbered from 0 or 1.
bool scan_rest(TextReader& r, int count, NodeList& list, bool has_markers) {
  ScannedPoints lines;
  lines.points = std::move(list.points);
  lines.attributes = std::move(list.attributes);
  lines.markers = std::move(list.markers);
  const bool scanned =
      format_on_two_threads(static_cast<std::size_t>(count))
          ? scan_point_lines_parallel(r.rest(), list.num_attributes, has_markers, lines)
          : scan_point_lines(r.rest(), list.num_attributes, has_markers, lines);
  const bool same = scanned && lines.count == static_cast<std::size_t>(count) &&
                    (lines.first_number == 0 || lines.first_number == 1);
  list.points = std::move(lines.points);
  list.attributes = std::move(lines.attributes);
  list.markers = std::move(lines.markers);
  if (!same) {
    // The TextReader loop reads them again from the start and names the problem.
    list.points.clear();
    list.attributes.clear();
    list.markers.clear();
    return false;
  }
  list.first_number = static_cast<int>(lines.first_number);
  r.skip_rest();
  return true;
}

}  // namespace

NodeList read_node_list(TextReader& r, bool rest_is_points) {
  if (!r.next_record()) r.fail("unexpected end of file: expected the point-list header");
  NodeList list;
  int count = take_count(r, "point count");
  if (!r.at_record_end()) {
    int dim = r.take_int("dimension");
    if (dim != 3)
      r.fail("dimension " + std::to_string(dim) +
             " is not supported: only 3D points (dimension 3)");
  }
  if (!r.at_record_end()) list.num_attributes = take_count(r, "attribute count");
  bool has_markers = take_flag(r, "boundary-marker flag");
  expect_record_end(r, "the point-list header");

  // A point line holds at least 4 numbers and 4 separators. Big lists go on huge pages
  // (memory/huge_pages.h): fewer page faults while they fill.
  std::size_t room = bounded_count(static_cast<std::size_t>(count), r, 8);
  memory::reserve_huge(list.points, room * 3);
  memory::reserve_huge(list.attributes, bounded_count(room * list.num_attributes, r, 2));
  if (has_markers) memory::reserve_huge(list.markers, room);
  if (rest_is_points && count > 0 && scan_rest(r, count, list, has_markers)) return list;

  // The first number fixes the numbering (0 or 1); later ones are only compared: TetGen reads
  // points in file order whatever they say, so a number out of sequence is a warning.
  ItemNumbering numbering("point");
  long long out_of_sequence = 0;
  std::string first_warning;
  for (int i = 0; i < count; ++i) {
    if (i == 0) {
      numbering.next(r, i, count, "points");
    } else {
      if (!r.next_record())
        r.fail("unexpected end of file: " + std::to_string(i) + " of " + std::to_string(count) +
               " points read");
      const int number = r.take_int("point number");
      const long long expected = static_cast<long long>(numbering.first()) + i;
      if (number != expected && out_of_sequence++ == 0)
        first_warning = r.name() + ":" + std::to_string(r.line()) + ": point number " +
                        std::to_string(number) + " is out of sequence (expected " +
                        std::to_string(expected) + "); points are taken in file order";
    }
    for (int k = 0; k < 3; ++k) list.points.push_back(r.take_double("coordinate"));
    for (int k = 0; k < list.num_attributes; ++k)
      list.attributes.push_back(r.take_double("point attribute"));
    if (has_markers) list.markers.push_back(r.take_int("point boundary marker"));
    if (!r.at_record_end()) expect_record_end(r, "point " + std::to_string(numbering.first() + i));
  }
  list.first_number = numbering.first();
  if (out_of_sequence > 0)
    list.warnings.push_back(first_warning + (out_of_sequence > 1
                                                 ? " (" + std::to_string(out_of_sequence) +
                                                       " point numbers out of sequence)"
                                                 : std::string()));
  return list;
}

std::string padded(long long value, int width) {
  std::string s = std::to_string(value);
  if (static_cast<int>(s.size()) < width) s.insert(0, width - s.size(), ' ');
  return s;
}

namespace {

char* put_text(char* p, const char* text, std::size_t len) {
  std::memcpy(p, text, len);
  return p + len;
}

}  // namespace

namespace {

struct PointLines {
  const std::vector<double>& points;
  std::size_t na;
  const std::vector<double>& attributes;
  const std::vector<int>& markers;
  bool write_markers;
  int first_number;

  // Bytes one line may take.
  std::size_t line_room() const {
    return kMaxIntChars + 4 + (3 + na) * (2 + kMaxDoubleChars) + 4 + kMaxIntChars + 1;
  }

  // Writes the lines of points [begin, end) at p (line_room() bytes each); returns the end.
  char* put(std::size_t begin, std::size_t end, char* p) const {
    for (std::size_t i = begin; i < end; ++i) {
      p = put_padded(p, static_cast<long long>(i) + first_number, 4);
      p = put_text(p, "    ", 4);
      p = put_double(p, points[3 * i]);
      p = put_text(p, "  ", 2);
      p = put_double(p, points[3 * i + 1]);
      p = put_text(p, "  ", 2);
      p = put_double(p, points[3 * i + 2]);
      for (std::size_t k = 0; k < na; ++k) {
        p = put_text(p, "  ", 2);
        p = put_double(p, attributes[i * na + k]);
      }
      if (write_markers) {
        p = put_text(p, "    ", 4);
        p = put_padded(p, markers[i], 0);
      }
      *p++ = '\n';
    }
    return p;
  }
};

// Checks the arrays, appends the header to `out` and returns the line formatter.
PointLines start_node_list(std::string& out, const std::vector<double>& points, int num_attributes,
                           const std::vector<double>& attributes, const std::vector<int>& markers,
                           const WriteOptions& w, const std::string& path) {
  std::size_t n = points.size() / 3;
  if (points.size() % 3 != 0 || num_attributes < 0 ||
      attributes.size() != n * static_cast<std::size_t>(num_attributes) ||
      (!markers.empty() && markers.size() != n))
    throw Error(ErrorKind::Input, path + ": inconsistent point arrays (" + std::to_string(n) +
                                      " points, " + std::to_string(attributes.size()) +
                                      " attribute values, " + std::to_string(markers.size()) +
                                      " markers)");
  bool write_markers = w.markers && !markers.empty();
  out += std::to_string(n) + "  3  " + std::to_string(num_attributes) + "  " +
         (write_markers ? "1" : "0") + "\n";
  return PointLines{points, static_cast<std::size_t>(num_attributes), attributes, markers,
                    write_markers, w.first_number};
}

}  // namespace

void append_node_list(std::string& out, const std::vector<double>& points, int num_attributes,
                      const std::vector<double>& attributes, const std::vector<int>& markers,
                      const WriteOptions& w, const std::string& path) {
  const PointLines lines = start_node_list(out, points, num_attributes, attributes, markers, w, path);
  const std::size_t n = points.size() / 3, room = lines.line_room();
  out.reserve(out.size() + n * (48 + 20 * lines.na));
  // In batches: the string grows by a batch's room, then shrinks to what was written.
  const std::size_t batch = std::max<std::size_t>(1, kBatchRoomBytes / room);
  for (std::size_t b = 0; b < n; b += batch) {
    const std::size_t e = std::min(n, b + batch), old = out.size();
    out.resize(old + (e - b) * room);
    char* end = lines.put(b, e, &out[old]);
    out.resize(static_cast<std::size_t>(end - out.data()));
  }
}

void write_node_list(StreamingTextFile& file, const std::vector<double>& points,
                     int num_attributes, const std::vector<double>& attributes,
                     const std::vector<int>& markers, const WriteOptions& w,
                     const std::string& path) {
  const PointLines lines =
      start_node_list(file.text(), points, num_attributes, attributes, markers, w, path);
  write_lines(
      file, points.size() / 3, lines.line_room(),
      [&](std::size_t begin, std::size_t end, char* p) { return lines.put(begin, end, p); });
}

}  // namespace tetmesh::io::detail
