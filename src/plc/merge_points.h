// Merging exactly duplicated input points (the first occurrence keeps its place).
#pragma once

#include <cstddef>
#include <vector>

namespace tetmesh::plc {

struct MergedPoints {
  std::vector<double> points;        // 3 per vertex, in order of first occurrence
  std::vector<int> vertex_of_input;  // input point -> vertex
  std::vector<int> input_of_vertex;  // vertex -> first input point with its coordinates
  std::size_t duplicates = 0;        // input points that were merged into an earlier one
};

// Sorts the points by coordinates (O(n log n)) so equal ones are neighbours. -0.0 and 0.0 are
// the same point. Throws Error{Input} for a non-finite coordinate (numbered from first_number).
MergedPoints merge_points(const std::vector<double>& coordinates, int first_number);

}  // namespace tetmesh::plc
