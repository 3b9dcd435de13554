// Exact volumes of a mesh's tets, in total and grouped by region attribute, so two meshes of
// the same PLC can be compared exactly (no Steiner points) or to a relative bound.
#pragma once

#include <string>
#include <vector>

#include "tetmesh/mesh_data.h"

namespace tetdiff {

struct GroupVolume {
  double key = 0;      // the tets' first attribute, or 0 for the total
  long long tets = 0;  // tets in the group
  double volume = 0;   // the exact volume rounded to a double
  std::string exact;   // 6 * volume as a reduced fraction "p/q": equal text, equal volume
};

struct Volumes {
  GroupVolume total;
  std::vector<GroupVolume> groups;  // by attribute, ascending; empty when the tets have none
};

// Signed volume sums (a negative tet lowers them) of mesh.tets' first four corners.
// Inputs: a mesh whose indices are valid (check them first). Never throws but bad_alloc.
Volumes exact_volumes(const tetmesh::MeshData& mesh);

}  // namespace tetdiff
