// Exact volumes of a mesh's tets, in total and grouped by region attribute, so two meshes of
// the same PLC can be compared exactly (no Steiner points) or to a relative bound.
#pragma once

#include <string>
#include <vector>

#include "tetmesh/mesh_data.h"

namespace tetdiff {

struct GroupVolume {
  double key = 0;       // the tets' first attribute, or 0 for the total and the pool
  bool pooled = false;  // the tets whose attribute no input region point gives
  long long tets = 0;   // tets in the group
  double volume = 0;    // the exact volume rounded to a double
  std::string exact;    // 6 * volume as a reduced fraction "p/q": equal text, equal volume
};

struct Volumes {
  GroupVolume total;
  // By attribute, ascending, then the pool (if any tet is in it); empty without attributes.
  std::vector<GroupVolume> groups;
};

// Signed volume sums (a negative tet lowers them) of mesh.tets' first four corners. Tets whose
// attribute is in `named` (the input's region attributes) are grouped by it, the others pooled:
// regions without a region point get 0 from TetGen 1.4's -A but 1, 2, ... from tetgen 1.5's.
// Inputs: a mesh whose indices are valid (check them first). Never throws but bad_alloc.
Volumes exact_volumes(const tetmesh::MeshData& mesh, const std::vector<double>& named);

}  // namespace tetdiff
