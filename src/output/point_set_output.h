// Assembles the output MeshData of a tetrahedralized point set from its tets.
#pragma once

#include <cstdint>
#include <vector>

#include "tetmesh/mesh_data.h"
#include "tetmesh/options.h"

namespace tetmesh::output {

// Input: the input points `in`; tets (4 per tet, positive, indices into in's points) and their
// neighbors (4 per tet, -1 on the hull), or, when no output needs neighbours (see
// needs_neighbors), an empty neighbors and the hull mask of each tet (bit f: face f is on the
// hull); duplicate_of (one per input point, -1 or the point it coincides with, which is then
// not used by any tet).
// Output: points with attributes and markers (input marker when nonzero, else 1 on the hull and
// 0 inside), duplicates left out unless -J; tets; hull faces (all faces with -f) with markers;
// edges with markers with -e; neighbours with -n; 10-node tets with -o2. first_number is the
// input's, or 0 with -z.
MeshData build_point_set_output(const Options& options, const MeshData& in, std::vector<int> tets,
                                std::vector<int> neighbors,
                                const std::vector<std::uint8_t>& hull_faces,
                                const std::vector<int>& duplicate_of);

// True when the switches ask for an output built from tet neighbours (-n, -f, -e, -o2).
inline bool needs_neighbors(const Options& options) {
  return options.neighbors || options.all_faces || options.edges || options.order == 2;
}

}  // namespace tetmesh::output
