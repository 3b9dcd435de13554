// Shape measures of one tetrahedron, shared by the -V report and the mesh writers that carry
// per-cell quality (VTK). Double precision: they describe a mesh, they prove nothing.
#pragma once

#include <array>
#include <cstddef>

#include "tetmesh/mesh_data.h"

namespace tetmesh::report {

struct TetQuality {
  double volume = 0;  // |det| / 6, never negative
  double shortest_edge = 0;
  double longest_edge = 0;
  double radius_edge_ratio = 0;  // circumradius / shortest edge; +infinity for a flat tet
  double min_dihedral = 0;       // degrees, in [0, 180]
  double max_dihedral = 0;       // degrees
  double aspect_ratio = 0;       // longest edge / inscribed-sphere diameter; +infinity if flat
  // The six dihedral angles in degrees, at edges (0,1) (0,2) (0,3) (1,2) (1,3) (2,3): the angle
  // at an edge lies between the two faces that contain it (0 where a face has no area).
  std::array<double, 6> dihedrals{};
};

// Every measure of the tet with corners p[0..3].
TetQuality tet_quality(const double* const p[4]);

// Measures of tet `t` of `mesh` (its first four corners; -o2 mid-edge nodes are ignored).
TetQuality tet_quality(const MeshData& mesh, std::size_t t);

}  // namespace tetmesh::report
