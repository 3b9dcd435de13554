// Per-tet shape measures for the report's histograms and its worst-quality highlighting:
// the core library's tet_quality (src/report/tet_quality.h) for every tet whose corners exist,
// with the volume signed. Floating point: they describe the mesh, they prove nothing.
#pragma once

#include <cstddef>
#include <vector>

#include "tetmesh/mesh_data.h"

namespace tetreport {

struct TetMeasures {
  // One entry per tet. A tet whose corners are not all existing points (the indices check
  // failed) is not measured: usable is 0 and its other entries are NaN.
  std::vector<char> usable;
  std::vector<double> volume;        // signed: > 0 for a positive tet, 0 flat, < 0 inverted
  std::vector<double> radius_edge;   // circumradius / shortest edge; +inf for a flat tet
  std::vector<double> min_dihedral;  // degrees
  std::vector<double> max_dihedral;  // degrees
};

TetMeasures measure_tets(const tetmesh::MeshData& mesh);

// True when every corner of tet t is an existing point.
bool tet_is_usable(const tetmesh::MeshData& mesh, std::size_t t);

}  // namespace tetreport
