// Which tets the failed checks point at, so the cut can draw them in red.
//
// An offender names a tet directly, or a face, edge or point by its vertices: the tets that
// contain those vertices are its culprits. A failing Delaunay face lists its 3 vertices and
// the two apexes; its culprits are the two tets made of 4 of those 5 vertices. Offenders
// given by coordinates only (facets, input points, segments) name no tet.
#pragma once

#include <cstddef>
#include <vector>

#include "tetmesh/mesh_data.h"
#include "tetverify/check_result.h"

namespace tetreport {

struct Culprits {
  std::vector<char> is_culprit;  // one per tet
  std::size_t count = 0;         // tets with is_culprit set
  // The culprit of the first offender of the first failed check that names one (the cut
  // goes through it by default); -1 when no offender names a tet.
  long long first = -1;
};

Culprits culprit_tets(const tetmesh::MeshData& mesh,
                      const std::vector<tetverify::CheckResult>& results);

}  // namespace tetreport
