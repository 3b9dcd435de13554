// The node order of a 10-node tetrahedron in other programs' files, as positions in ours.
//
// tetmesh's -o2 tets list the 4 corners, then the midpoints of the edges in
// output::kSecondOrderEdges order (Debian tetgen 1.5's). VTK_QUADRATIC_TETRA (VTK's file-format
// documentation, cell type 24) lists the corners, then edges (0,1) (1,2) (2,0) (0,3) (1,3)
// (2,3); gmsh's 10-node tetrahedron (element type 11, gmsh manual "Node ordering") lists the
// same edges except that the last two are swapped: (0,1) (1,2) (2,0) (3,0) (3,2) (3,1).
#pragma once

#include <array>

#include "output/edges.h"

namespace tetmesh::io {

constexpr int kVtkQuadraticTetEdges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}};
constexpr int kGmshTet10Edges[6][2] = {{0, 1}, {1, 2}, {2, 0}, {3, 0}, {3, 2}, {3, 1}};

// order[i] = position in a tetmesh 10-node tet of node i of a tet whose mid-edge nodes follow
// `edges` (corners keep their place).
inline std::array<int, 10> tet10_order(const int (&edges)[6][2]) {
  std::array<int, 10> order{0, 1, 2, 3, -1, -1, -1, -1, -1, -1};
  for (int i = 0; i < 6; ++i)
    for (int k = 0; k < 6; ++k) {
      const int a = output::kSecondOrderEdges[k][0], b = output::kSecondOrderEdges[k][1];
      if ((edges[i][0] == a && edges[i][1] == b) || (edges[i][0] == b && edges[i][1] == a))
        order[4 + i] = 4 + k;
    }
  return order;
}

}  // namespace tetmesh::io
