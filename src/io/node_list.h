// The point list of .node files, which is also part 1 of .poly and .smesh files and the
// format of -i points: header "<n> [dim 3] [#attributes] [markers 0|1]", then one line per
// point "<i> <x> <y> <z> [attributes] [marker]".
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "io/number_format.h"
#include "io/text_reader.h"
#include "io/write_text_file.h"
#include "tetmesh/io.h"

namespace tetmesh::io::detail {

struct NodeList {
  int first_number = -1;  // -1 while no point line has been read (count 0)
  std::vector<double> points;
  int num_attributes = 0;
  std::vector<double> attributes;
  std::vector<int> markers;  // empty when the header declares no markers
  // "name:line: ..." for what TetGen accepts but a careful writer would not do: point numbers
  // out of sequence (TetGen takes points in file order and ignores numbers after the first).
  std::vector<std::string> warnings;
};

// Reads the header (the next record) and the point lines after it. `rest_is_points` says that
// nothing but the point lines follows the header (a .node file): big lists are then scanned
// on two threads by scan_point_lines, and read by TextReader only when that scan fails.
NodeList read_node_list(TextReader& r, bool rest_is_points = false);

// Appends the header and point lines in TetGen's layout, numbering from w.first_number.
// `path` names the output in errors about inconsistent array sizes.
void append_node_list(std::string& out, const std::vector<double>& points, int num_attributes,
                      const std::vector<double>& attributes, const std::vector<int>& markers,
                      const WriteOptions& w, const std::string& path);

// The same written to a streaming file; big lists are formatted on two threads (write_lines).
void write_node_list(StreamingTextFile& file, const std::vector<double>& points,
                     int num_attributes, const std::vector<double>& attributes,
                     const std::vector<int>& markers, const WriteOptions& w,
                     const std::string& path);

// Right-aligns an integer in `width` columns, as TetGen's "%4d"-style columns do.
std::string padded(long long value, int width);

}  // namespace tetmesh::io::detail
