// Compares the meshes two meshers made from the same input, by coordinates (tetgen may number
// points differently and keep unused ones), after each was verified on its own.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "tetmesh/mesh_data.h"

namespace tetdiff {

// One kind of item on which the sides disagree, with the first few differing items.
struct Difference {
  std::string what;                // "tets", "hull faces", "points", ...
  std::size_t only_a = 0;          // items only side A has
  std::size_t only_b = 0;          // items only side B has
  std::vector<std::string> first;  // "tet 12 of tetmesh (x y z | ...) not in tetgen"
};

struct Comparison {
  std::vector<Difference> differences;  // empty: the sides agree on everything compared
  std::vector<std::string> compared;    // what was compared ("tets 5993", "hull faces 812")
  std::vector<std::string> skipped;     // what was not, and why
};

struct SideMesh {
  std::string name;
  const tetmesh::MeshData* mesh;
  bool general_position;  // the verifier found no cospherical/coplanar degeneracy
  bool hull_coplanar;     // the verifier found coplanar neighbouring hull faces
};

// Point sets: used vertices, hull (faces, or boundary vertices when hull points are coplanar),
// all output points (-J, -o2), and in general position the tets, .face and .edge sets.
Comparison compare_point_set_meshes(const SideMesh& a, const SideMesh& b, std::size_t max_items);

// PLCs (-p): compare_plc.h.

}  // namespace tetdiff
